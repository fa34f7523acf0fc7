- add: camera
  width: 40
  height: 20
  field-of-view: 1.0
  from: [0, 1.5, -5]
  to: [0, 1, 0]
  up: [0, 1, 0]
- add: sphere
  transform:
    - [translat, 1, 2, 3]
    - [scale, 1, 2]
