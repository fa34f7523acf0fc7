- add: camera
  width: [64, 32
