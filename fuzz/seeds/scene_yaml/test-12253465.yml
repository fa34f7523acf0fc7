- add: camera
  width: 40
  height: 20
  field-of-view: 1.0
  from: [0, 1.5, -5]
  to: [0, 1, 0]
  up: [0, 1, 0]
- add: sphre
- add: cube
  material:
    colour: [1, 0, 0]
- add: cylinder
  min: 2
  max: 1
- add: light
  at: [0, 1]
  intensity: [1, 1, 1]
