// optics.pov -- POV-Ray 3.7 half of a glint/POV-Ray benchmark pair for Fresnel reflection,
// absorption (fade) and dispersion; its glint half is optics.toml beside it. Written in the style of bench/povray/whitted.pov.
// Render: povray -D -A +W640 +H480 +FN +Ibench/povray/optics.pov +O/tmp/optics.png
//
// What POV-Ray 3.7 does with each feature (bench/PEERS.md, "The optics pair", gives the sources):
//  * reflection { 0, 1 fresnel }: reflectivity = exact unpolarised Fresnel F(cos_i, n_t/n_i),
//    1 under total internal reflection. conserve_energy multiplies the transmitted (filter/transmit)
//    part by (1 - F); without it the transmitted part is not reduced.
//  * fade_distance D, fade_power P, fade_color C: a ray leaving the object after travelling d inside
//    is multiplied by C + (1 - C)/(1 + (d/D)^P), or by exp(-(1 - C) d/D) when P >= 1000.
//    Only the transmitted/TIR ray is faded, not a partial reflection off the inside of the surface.
//  * dispersion X, dispersion_samples N: the first dispersive surface splits a ray into N bands,
//    band i (0..N-1) at wavelength 380 + 350 (i + 0.5)/N nm with index n X^(-(lambda - 555)/350),
//    weighted by a table-based hue and averaged.
#version 3.7;

#ifndef (Max_Depth) #declare Max_Depth = 8; #end
#ifndef (Min_Weight) #declare Min_Weight = 0.001; #end
// dispersion samples (POV-Ray's default 7, as glint's); Declare=Disp_Samples=N
#ifndef (Disp_Samples) #declare Disp_Samples = 7; #end

global_settings {
  assumed_gamma 1.0
  ambient_light rgb 1
  max_trace_level Max_Depth + 1
  adc_bailout Min_Weight
}

background { rgb <0.22, 0.42, 0.82> }

camera {
  perspective
  location <0.0, 1.7, -6.5>
  sky y
  up y
  right x * image_width / image_height
  angle 2 * degrees(atan(tan(radians(40 / 2)) * image_width / image_height))
  look_at <0.2, 1.1, 1.5>
}

light_source { <-6.0, 9.0, -6.0> color rgb 0.85 }
light_source { < 7.0, 6.0, -3.0> color rgb 0.35 }

#declare Checkerboard = texture {
  pigment { checker rgb <0.85, 0.08, 0.03>, rgb <0.95, 0.78, 0.08> translate -0.5 * y }
  finish { ambient 0.12 diffuse 0.8 phong 0.15 phong_size 20 specular 0 reflection 0 }
}
plane { y, 0 texture { Checkerboard } }

// Fresnel glass: all the light the surface does not reflect is transmitted (transmit 1,
// conserve_energy scales it by 1 - F). Shadow feelers see filter colour 1 (clear), faded only by
// fade_*. Outside: a Phong highlight; inside (interior_texture): no local colour, as glint's
// shade_inside = false.
#declare Fresnel_Glass = texture {
  pigment { rgbt <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 phong 1 phong_size 300 specular 0
           reflection { 0, 1 fresnel } conserve_energy }
}
#declare Fresnel_Glass_Inside = texture {
  pigment { rgbt <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 phong 0 specular 0
           reflection { 0, 1 fresnel } conserve_energy }
}

// 1. Dispersive prism: an equilateral triangular bar (side 1.2, on the floor, axis along x),
//    built as the intersection of a box and two tilted half-spaces (planes).
#declare W = 0.6;   // half the base width
intersection {
  box { <-1.0, 0, -W>, <1.0, 1.04, W> }                                     // ends, base, apex
  plane { y, 0 rotate -60 * x translate -W * z }                           // face towards -z
  plane { y, 0 rotate  60 * x translate  W * z }                           // face towards +z
  texture { Fresnel_Glass }
  interior_texture { Fresnel_Glass_Inside }
  interior { ior 1.52 dispersion 1.1 dispersion_samples Disp_Samples }
  scale <0.8, 1, 1>
  rotate -20 * y
  translate <-0.85, 0.001, 0.1>
}

// 2. Green absorbing glass block: exponential (Beer-Lambert) fade, fade_power >= 1000.
box {
  <-0.5, 0, -0.5>, <0.5, 1.4, 0.5>
  texture { Fresnel_Glass }
  interior_texture { Fresnel_Glass_Inside }
  interior { ior 1.5 fade_distance 0.7 fade_power 1001 fade_color <0.35, 0.85, 0.6> }
  rotate 30 * y
  translate <-2.4, 0.001, 2.9>
}

// 3. Clear dispersive glass ball with Fresnel reflection and a mild amber fade (power 2).
sphere {
  <1.35, 1.0, 1.6>, 1.0
  texture { Fresnel_Glass }
  interior_texture { Fresnel_Glass_Inside }
  interior { ior 1.5 dispersion 1.04 dispersion_samples Disp_Samples
             fade_distance 2.5 fade_power 2 fade_color <1.0, 0.75, 0.4> }
}
