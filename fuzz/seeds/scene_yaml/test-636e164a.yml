- add: camera
  width: 40
  height: 20
  field-of-view: 1.0
  from: [0, 1.5, -5]
  to: [0, 1, 0]
  up: [0, 1, 0]
- define: a
  extend: b
  value:
    diffuse: 0.5
- define: b
  extend: a
  value:
    specular: 0.5
