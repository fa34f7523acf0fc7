// area-light.pov -- POV-Ray 3.7 half of a glint/POV-Ray pair for time to equal quality
// (bench/quality.sh); its glint half is area-light.toml beside it: bench/povray/whitted.pov with
// its key light an area light.
// Render: povray -D -A +W640 +H360 +FN +Ibench/quality/area-light.pov +O/tmp/area-light.png
#version 3.7;

// glint's max_depth (-d N; the TOML says 8): override with Declare=Max_Depth=N on the command
// line. max_trace_level N + 1 shades N + 1 hits along a path (camera + N bounces), as glint does.
#ifndef (Max_Depth) #declare Max_Depth = 8; #end
// glint's min_weight (--min-weight W; default 0.001): override with Declare=Min_Weight=W
#ifndef (Min_Weight) #declare Min_Weight = 0.001; #end
// The area light's N x N grid (Declare=Area_N=N; 2^k + 1 suits adaptive subdivision).
#ifndef (Area_N) #declare Area_N = 5; #end
// POV-Ray puts its N points at the ends and N - 2 between of an axis A and jitters each by
// half a spacing either way (trace.cpp, TraceAreaLightSubsetShadowRay), so the points cover
// A N / (N - 1): A = 4 (N - 1) / N covers glint's 4 x 4 rectangle in N x N strata, each
// point in its stratum, as glint's jittered strata are.
// Its adaptive level (Declare=Area_Adaptive=100, POV-Ray's default, samples every point).
#ifndef (Area_Adaptive) #declare Area_Adaptive = 1; #end
#declare Area_Axis = 4 * (Area_N - 1) / Area_N;

global_settings {
  assumed_gamma 1.0      // colours are linear, as in glint
  ambient_light rgb 1    // [render] ambient = [1, 1, 1]
  max_trace_level Max_Depth + 1
  adc_bailout Min_Weight
}

// [render] background
background { rgb <0.22, 0.42, 0.82> }

// [camera] fov 40 is vertical in glint; POV-Ray's angle is horizontal.
camera {
  perspective
  location <0.0, 1.7, -6.5>
  sky y
  up y
  right x * image_width / image_height
  angle 2 * degrees(atan(tan(radians(40 / 2)) * image_width / image_height))
  look_at <0.2, 1.1, 1.5>
}

// [[light]] point lights, intensity = white * intensity, no falloff
light_source {
  <1.0, 7.0, 9.0> color rgb 0.85   // behind the balls: their shadows fall towards the camera
  area_light <Area_Axis, 0, 0>, <0, 0, Area_Axis>, Area_N, Area_N
  adaptive Area_Adaptive
  jitter
}
light_source { < 7.0, 6.0, -3.0> color rgb 0.35 }

// [materials.checkerboard]: glint's checker is 2D on the plane's (u, v) = (x, z), colors[0]
// on [0,1)x[0,1). POV's checker is 3D: evaluating it at y = 0.5 (translate -0.5*y) keeps
// floor(y) = 0 for hits a hair above or below y = 0, so the parity is floor(x) + floor(z)
// and the first colour is on the square at the origin, as in glint.
#declare Checkerboard = texture {
  pigment { checker rgb <0.85, 0.08, 0.03>, rgb <0.95, 0.78, 0.08> translate -0.5 * y }
  finish { ambient 0.12 diffuse 0.8 phong 0.15 phong_size 20 specular 0 reflection 0 }
}

// [materials.silvered] = preset mirror + color [0.6, 0.62, 0.7], diffuse 0.1, reflective 0.8:
// ambient 0, specular 1 (Phong), shininess 1000.
#declare Silvered = texture {
  pigment { rgb <0.6, 0.62, 0.7> }
  finish { ambient 0 diffuse 0.1 phong 1 phong_size 1000 specular 0 reflection 0.8 }
}

// Ready material glass: white, ambient 0, diffuse 0, Phong specular 1 with shininess 300,
// reflective R0 = ((1.51 - 1) / 2.51)^2, transparency 1 - R0, ior 1.51.
// transmit t gives POV's filter colour F = t (shadow feelers and refracted rays) and opacity
// 1 - t, which only scales ambient and diffuse, both 0 here.
#declare R0 = pow((1.51 - 1) / (1.51 + 1), 2);
#declare Glass = texture {
  pigment { rgbt <1, 1, 1, 1 - R0> }
  finish { ambient 0 diffuse 0 phong 1 phong_size 300 specular 0 reflection R0 }
}
// glint adds no local colour (no highlight) at hits from inside a transparent object;
// POV-Ray's interior_texture is what a ray meeting the back of the surface sees.
#declare Glass_Inside = texture {
  pigment { rgbt <1, 1, 1, 1 - R0> }
  finish { ambient 0 diffuse 0 phong 0 specular 0 reflection R0 }
}

// floor: glint's plane is y = 0 with normal +y
plane { y, 0 texture { Checkerboard } }

sphere { <1.4, 1.35, 2.6>, 1.35 texture { Silvered } }

sphere {
  <-0.9, 1.0, 0.2>, 1.0
  texture { Glass }
  interior_texture { Glass_Inside }
  interior { ior 1.51 }
}
