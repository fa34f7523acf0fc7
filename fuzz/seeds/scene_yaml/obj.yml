# OBJ files are found next to the scene file.
- add: camera
  width: 20
  height: 10
  field-of-view: 1.0
  from: [0, 0, -5]
  to: [0, 0, 0]
  up: [0, 1, 0]

- add: obj
  file: triangle-smooth.obj

- add: obj
  file: triangle-flat.obj
  transform:
    - [translate, 3, 0, 0]
