- add: group
  children:
    - add: camera
