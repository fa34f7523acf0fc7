# Reflection and refraction with The Ray Tracer Challenge's shading rules, in the book's
# YAML format (an original scene written for glint): a checkered floor, two walls (rings
# and stripes), a glass ball with a bubble of air inside it, a mirror cube, a gradient
# cylinder, a cone, and a group of small balls. Schlick's approximation mixes reflection
# and refraction where a material does both; shadows are full; recursion stops at depth 5.
#
#   glint render examples/rtc/glass-and-mirrors.yml             # glass-and-mirrors.png
#   glint render examples/rtc/glass-and-mirrors.yml -o out.ppm  # the book's P3 PPM
#   glint explain examples/rtc/glass-and-mirrors.yml --pixel 330,250

- add: camera
  width: 640
  height: 400
  field-of-view: 1.0
  from: [1.5, 2.2, -6.0]
  to: [0.2, 0.9, 0.5]
  up: [0, 1, 0]

- add: light
  at: [-6, 8, -7]
  intensity: [1, 1, 1]

- add: light
  at: [6, 5, -4]
  intensity: [0.35, 0.35, 0.4]

- define: glass
  value:
    color: [0.05, 0.05, 0.05]
    ambient: 0
    diffuse: 0.05
    specular: 1
    shininess: 300
    reflective: 0.9
    transparency: 0.95
    refractive-index: 1.52

- define: green-glass
  extend: glass
  value:
    color: [0, 0.12, 0.04]

- define: air
  extend: glass
  value:
    color: [0, 0, 0]
    diffuse: 0
    refractive-index: 1.0

- define: on-the-floor
  value:
    - [translate, 0, 1, 0]

# the floor
- add: plane
  material:
    pattern:
      type: checkers
      colors:
        - [0.85, 0.85, 0.8]
        - [0.2, 0.22, 0.3]
      transform:
        - [rotate-y, 0.4]
    specular: 0
    reflective: 0.15

# the back wall, with rings centred behind the glass ball
- add: plane
  transform:
    - [rotate-x, 1.5707963]
    - [translate, 0, 0, 4]
  material:
    pattern:
      type: rings
      colors:
        - [0.75, 0.55, 0.35]
        - [0.6, 0.4, 0.25]
      transform:
        - [scale, 0.5, 0.5, 0.5]
        - [translate, -1, 0, -1.5]
    ambient: 0.15
    specular: 0

# the left wall, striped
- add: plane
  transform:
    - [rotate-z, 1.5707963]
    - [translate, -4, 0, 0]
  material:
    pattern:
      type: stripes
      colors:
        - [0.4, 0.5, 0.65]
        - [0.5, 0.6, 0.75]
      transform:
        - [scale, 0.3, 0.3, 0.3]
    ambient: 0.15
    specular: 0

# a glass ball with a bubble of air in it
- add: sphere
  transform:
    - on-the-floor
    - [translate, -1, 0, 0]
  material: green-glass

- add: sphere
  transform:
    - [scale, 0.45, 0.45, 0.45]
    - [translate, -1.2, 1.15, -0.2]
  material: air
  shadow: false

# a mirror cube, turned
- add: cube
  transform:
    - [scale, 0.7, 0.7, 0.7]
    - [rotate-y, 0.6]
    - [translate, 2.3, 0.7, 1.0]
  material:
    color: [0.05, 0.05, 0.07]
    diffuse: 0.2
    specular: 1
    shininess: 400
    reflective: 0.85

# a cylinder with a gradient round it, closed
- add: cylinder
  min: 0
  max: 1.6
  closed: true
  transform:
    - [scale, 0.35, 1, 0.35]
    - [translate, 0.9, 0, -1.5]
  material:
    pattern:
      type: gradient
      colors:
        - [0.9, 0.2, 0.2]
        - [0.9, 0.8, 0.2]
      transform:
        - [scale, 2, 1, 1]
        - [translate, -1, 0, 0]
    specular: 0.4
    shininess: 40

# a cone on its base, point up
- add: cone
  min: -1
  max: 0
  closed: true
  transform:
    - [scale, 0.45, 1.2, 0.45]
    - [translate, -2.4, 1.2, -0.6]
  material:
    color: [0.3, 0.7, 0.4]
    specular: 0.3
    shininess: 20

# a group of small balls in front
- add: group
  transform:
    - [translate, 0.1, 0, -2.2]
  children:
    - add: sphere
      transform:
        - [scale, 0.25, 0.25, 0.25]
        - [translate, 0, 0.25, 0]
      material:
        color: [0.9, 0.9, 0.95]
        reflective: 0.3
    - add: sphere
      transform:
        - [scale, 0.2, 0.2, 0.2]
        - [translate, 0.6, 0.2, 0.2]
      material:
        color: [0.2, 0.4, 0.9]
    - add: sphere
      transform:
        - [scale, 0.15, 0.15, 0.15]
        - [translate, -0.5, 0.15, -0.1]
      material:
        color: [0.9, 0.5, 0.1]
