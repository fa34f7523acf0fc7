# The Ray Tracer Challenge's "default world" (chapter 7) as a scene file: a light at
# (-10, 10, -10), a unit sphere of colour (0.8, 1.0, 0.6) and inside it a sphere scaled by
# half, seen by the book's 11 x 11 camera with a field of view of pi / 2. The book says
# pixel (5, 5) of this render is (0.38066, 0.47583, 0.2855):
#
#   glint explain examples/rtc/default-world.yml --pixel 5,5 --format json
#
# prints that colour as "pixel": {"color": ...}. Written for glint from the book's numbers.

- add: camera
  width: 11
  height: 11
  field-of-view: 1.5707963267948966
  from: [0, 0, -5]
  to: [0, 0, 0]
  up: [0, 1, 0]

- add: light
  at: [-10, 10, -10]
  intensity: [1, 1, 1]

- add: sphere
  material:
    color: [0.8, 1.0, 0.6]
    diffuse: 0.7
    specular: 0.2

- add: sphere
  transform:
    - [scale, 0.5, 0.5, 0.5]
