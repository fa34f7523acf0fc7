- add: camera
  width: 100
  height: 50
  field-of-view: 0.785      # radians, across the longer side of the image
  from: [0, 1.5, -5]
  to: [0, 1, 0]
  up: [0, 1, 0]

- add: light
  at: [-10, 10, -10]
  intensity: [1, 1, 1]

- define: red
  value:
    color: [1, 0.2, 0.2]
    specular: 0.3

- define: shiny-red
  extend: red                # red's keys, then these
  value:
    reflective: 0.2

- add: plane
  material:
    pattern:
      type: checkers
      colors: [[1, 1, 1], [0, 0, 0]]

- add: sphere
  material: shiny-red
  transform:
    - [translate, 0, 1, 0]
