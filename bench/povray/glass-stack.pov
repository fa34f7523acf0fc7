// POV-Ray 3.7 equivalent of examples/glass-stack.toml (glint), for the peer comparison.
// See README.md in this folder for how each glint feature maps to POV-Ray SDL, and its
// glass-stack section for where the two renderers' rules for overlapping media differ.
// Render: povray -D +WT2 -A +W1920 +H1080 +FN +Ibench/povray/glass-stack.pov +O/tmp/pov-glass-stack.png
// The diamond's mesh2 below is written by bench/povray/glass-stack-diamond.py from the TOML.
#version 3.7;

// glint's max_depth (-d N; the TOML says 10): override with Declare=Max_Depth=N.
#ifndef (Max_Depth) #declare Max_Depth = 10; #end
// glint's min_weight (--min-weight W; default 0.001): override with Declare=Min_Weight=W
#ifndef (Min_Weight) #declare Min_Weight = 0.001; #end

global_settings {
  assumed_gamma 1.0      // colours are linear, as in glint
  ambient_light rgb 1    // [render] ambient: glint's default [1, 1, 1]
  max_trace_level Max_Depth + 1
  adc_bailout Min_Weight
}

background { rgb <0.36, 0.52, 0.78> }

// [camera] fov 36 is vertical in glint; POV-Ray's angle is horizontal.
camera {
  perspective
  location <0.3, 2.4, -6.4>
  sky y
  up y
  right x * image_width / image_height
  angle 2 * degrees(atan(tan(radians(36 / 2)) * image_width / image_height))
  look_at <0.05, 1.05, 0.6>
}

light_source { <-5.0, 8.0, -6.0> color rgb 0.8 }
light_source { < 6.5, 6.0, -4.0> color rgb 0.4 }

// [materials.table]: checker scale 0.5. Moving POV's 3D checker down half a cube (in
// pattern space, before the scale) keeps floor(y) = 0 for hits a hair above or below y = 0.
plane {
  y, 0
  texture {
    pigment { checker rgb <0.86, 0.84, 0.78>, rgb <0.16, 0.2, 0.34> translate -0.5 * y scale 0.5 }
    finish { ambient 0.12 diffuse 0.8 phong 0.1 phong_size 25 specular 0 reflection 0 }
  }
}

// [materials.clay]
sphere {
  <-1.2, 0.55, 2.7>, 0.55
  texture {
    pigment { rgb <0.9, 0.38, 0.12> }
    finish { ambient 0.12 diffuse 0.8 phong 0.4 phong_size 60 specular 0 reflection 0 }
  }
}

// A clear dielectric as glint's ready materials make it: white, ambient 0, diffuse 0, a
// Phong highlight of strength 1, reflection R, and a filter colour F = T (transmit for grey
// T, filter with the colour T for coloured T: F = C*f + t either way). The opacity
// 1 - f - t only scales ambient and diffuse, both 0. glint adds no local colour at hits
// from inside a transparent object: the interior_texture is what a ray meeting the back of
// the surface sees, so it has no highlight.
#macro Dielectric(Pig, R, Size)
  texture { pigment { Pig } finish { ambient 0 diffuse 0 phong 1 phong_size Size specular 0 reflection R } }
  interior_texture { pigment { Pig } finish { ambient 0 diffuse 0 phong 0 specular 0 reflection R } }
#end

// Overlapping media (README.md, "glass-stack"). Where a ray leaves an object that is not the
// one it entered last, POV-Ray goes on unbent (relative ior 1) but still shades the surface:
// it filters the ray and adds the reflection. glint's rule for that surface is a false hit
// (Schmidt and Budge 2002): no surface at all. Where most rays that meet the back of an
// object inside another object meet it as such a false hit, that back is made clear there
// (the object pattern picks the texture by whether the point is inside Other), so POV-Ray
// passes those rays as glint does.
#declare Clear = texture { pigment { rgbt 1 } finish { ambient 0 diffuse 0 phong 0 specular 0 reflection 0 } }
#macro Dielectric_Overlapping(Pig, R, Size, Other)
  texture { pigment { Pig } finish { ambient 0 diffuse 0 phong 1 phong_size Size specular 0 reflection R } }
  interior_texture {
    object { Other texture { pigment { Pig } finish { ambient 0 diffuse 0 phong 0 specular 0 reflection R } } texture { Clear } }
  }
#end
// A shadow feeler in POV-Ray is filtered by the texture of each surface it crosses, so the
// clear backs would let it through unfiltered, where glint's feeler is filtered at every
// crossing. Objects with clear backs are therefore no_shadow, and their shadow is cast by a
// copy with the plain textures that no other ray sees (no_image no_reflection).
#macro Shadow_Of(Shape, Pig, R, Size)
  object { Shape Dielectric(Pig, R, Size) no_image no_reflection }
#end

// Ready material glass: R0 = ((1.51 - 1) / 2.51)^2, transparency 1 - R0, shininess 300.
#declare R_Glass = pow((1.51 - 1) / (1.51 + 1), 2);
#declare Glass_Pigment = pigment { rgbt <1, 1, 1, 1 - R_Glass> }
// [materials.clear_water]: ready material water (ior 1.333, shininess 200, reflection
// R0 = 0.020373) with transparency 0.979627, no tint.
#declare R_Water = pow((1.333 - 1) / (1.333 + 1), 2);
#declare Water_Pigment = pigment { rgbt <1, 1, 1, 0.979627> }

// The tumbler, lifted 2 mm off the table (a CSG is one interior, as in glint), and the water,
// reaching 4 mm into its wall and 6 mm into its base. Every ray glint traces that meets the
// back of the tumbler inside the water, or the back of the water inside the tumbler, meets
// it as a false hit (README.md shows why), so both backs are clear there.
#declare Tumbler_Shape = difference {
  cylinder { <-1.55, 0.002, 0.7>, <-1.55, 2.1, 0.7>, 0.75 }
  cylinder { <-1.55, 0.16, 0.7>, <-1.55, 2.3, 0.7>, 0.67 }
}
#declare Water_Shape = cylinder { <-1.55, 0.1, 0.7>, <-1.55, 1.35, 0.7>, 0.71 }
object {
  Tumbler_Shape
  Dielectric_Overlapping(Glass_Pigment, R_Glass, 300, Water_Shape)
  interior { ior 1.51 }
  no_shadow
}
Shadow_Of(Tumbler_Shape, Glass_Pigment, R_Glass, 300)
object {
  Water_Shape
  Dielectric_Overlapping(Water_Pigment, R_Water, 200, Tumbler_Shape)
  interior { ior 1.333 }
  no_shadow
}
Shadow_Of(Water_Shape, Water_Pigment, R_Water, 200)

// Ready material diamond: ior 2.417, R0 = ((2.417 - 1) / 3.417)^2, shininess 800. POV-Ray
// takes the other winding of a triangle's corners as its outside than glint and OBJ do, so the
// script writes each triangle's corners reversed: without that, the interior_texture would be
// seen from outside and the highlights from inside.
#declare R_Diamond = pow((2.417 - 1) / (2.417 + 1), 2);
// BEGIN diamond mesh
// examples/glass-stack.toml: object "diamond", meshes/brilliant.obj with transform [('scale', 0.7), ('rotate_x', -26), ('rotate_y', 15), ('translate', [0.0, 0.66, -1.0])];
// 57 vertices, 110 triangles, written by bench/povray/glass-stack-diamond.py.
#declare Diamond_Mesh = mesh2 {
  vertex_vectors { 57,
    <0.331115276, 0.875814292, -1.197694893>,
    <0.287180907, 0.990815220, -0.941818211>,
    <0.059060676, 1.038449987, -0.779582558>,
    <-0.219615067, 0.990815220, -0.806022639>,
    <-0.385601687, 0.875814292, -1.005651161>,
    <-0.341667318, 0.760813364, -1.261527843>,
    <-0.113547087, 0.713178596, -1.423763497>,
    <0.165128656, 0.760813364, -1.397323415>,
    <0.511135181, 0.864032832, -1.003936836>,
    <0.298616907, 0.991077393, -0.677324046>,
    <-0.097271850, 0.991077393, -0.571245974>,
    <-0.444624469, 0.864032832, -0.747841810>,
    <-0.539966810, 0.684364576, -1.103664267>,
    <-0.327448535, 0.557320015, -1.430277057>,
    <0.068440222, 0.557320015, -1.536355130>,
    <0.415792841, 0.684364576, -1.359759294>,
    <0.674559655, 0.672583117, -1.187101408>,
    <0.685406411, 0.790013147, -0.940747197>,
    <0.591664160, 0.889565831, -0.704315449>,
    <0.407604272, 0.956084751, -0.513801647>,
    <0.161249089, 0.979442919, -0.398210209>,
    <-0.109896478, 0.956084751, -0.375137739>,
    <-0.364553918, 0.889565831, -0.448097587>,
    <-0.563952962, 0.790013147, -0.605982362>,
    <-0.677736502, 0.672583117, -0.824754745>,
    <-0.688583257, 0.555153087, -1.071108955>,
    <-0.594841007, 0.455600402, -1.307540703>,
    <-0.410781119, 0.389081482, -1.498054505>,
    <-0.164425935, 0.365723314, -1.613645943>,
    <0.106719631, 0.389081482, -1.636718413>,
    <0.361377072, 0.455600402, -1.563758565>,
    <0.560776116, 0.555153087, -1.405873790>,
    <0.677736502, 0.647416883, -1.175245255>,
    <0.688583257, 0.764846913, -0.928891045>,
    <0.594841007, 0.864399598, -0.692459297>,
    <0.410781119, 0.930918518, -0.501945495>,
    <0.164425935, 0.954276686, -0.386354057>,
    <-0.106719631, 0.930918518, -0.363281587>,
    <-0.361377072, 0.864399598, -0.436241435>,
    <-0.560776116, 0.764846913, -0.594126210>,
    <-0.674559655, 0.647416883, -0.812898592>,
    <-0.685406411, 0.529986853, -1.059252803>,
    <-0.591664160, 0.430434169, -1.295684551>,
    <-0.407604272, 0.363915249, -1.486198353>,
    <-0.161249089, 0.340557081, -1.601789791>,
    <0.109896478, 0.363915249, -1.624862261>,
    <0.364553918, 0.430434169, -1.551902413>,
    <0.563952962, 0.529986853, -1.394017638>,
    <0.345837736, 0.330683479, -0.926382539>,
    <0.308534638, 0.428325655, -0.709128922>,
    <0.114847981, 0.468770391, -0.571381500>,
    <-0.121763295, 0.428325655, -0.593830938>,
    <-0.262695535, 0.330683479, -0.763326541>,
    <-0.225392436, 0.233041304, -0.980580158>,
    <-0.031705780, 0.192596568, -1.118327580>,
    <0.204905496, 0.233041304, -1.095878142>,
    <0.070022064, 0.105301615, -0.738674100>
  }
  face_indices { 110,
    <0, 1, 2>,
    <0, 2, 3>,
    <0, 3, 4>,
    <0, 4, 5>,
    <0, 5, 6>,
    <0, 6, 7>,
    <0, 8, 1>,
    <0, 15, 16>,
    <0, 16, 8>,
    <8, 16, 17>,
    <8, 17, 18>,
    <1, 9, 2>,
    <1, 8, 18>,
    <1, 18, 9>,
    <9, 18, 19>,
    <9, 19, 20>,
    <2, 10, 3>,
    <2, 9, 20>,
    <2, 20, 10>,
    <10, 20, 21>,
    <10, 21, 22>,
    <3, 11, 4>,
    <3, 10, 22>,
    <3, 22, 11>,
    <11, 22, 23>,
    <11, 23, 24>,
    <4, 12, 5>,
    <4, 11, 24>,
    <4, 24, 12>,
    <12, 24, 25>,
    <12, 25, 26>,
    <5, 13, 6>,
    <5, 12, 26>,
    <5, 26, 13>,
    <13, 26, 27>,
    <13, 27, 28>,
    <6, 14, 7>,
    <6, 13, 28>,
    <6, 28, 14>,
    <14, 28, 29>,
    <14, 29, 30>,
    <7, 15, 0>,
    <7, 14, 30>,
    <7, 30, 15>,
    <15, 30, 31>,
    <15, 31, 16>,
    <16, 33, 17>,
    <16, 32, 33>,
    <17, 34, 18>,
    <17, 33, 34>,
    <18, 35, 19>,
    <18, 34, 35>,
    <19, 36, 20>,
    <19, 35, 36>,
    <20, 37, 21>,
    <20, 36, 37>,
    <21, 38, 22>,
    <21, 37, 38>,
    <22, 39, 23>,
    <22, 38, 39>,
    <23, 40, 24>,
    <23, 39, 40>,
    <24, 41, 25>,
    <24, 40, 41>,
    <25, 42, 26>,
    <25, 41, 42>,
    <26, 43, 27>,
    <26, 42, 43>,
    <27, 44, 28>,
    <27, 43, 44>,
    <28, 45, 29>,
    <28, 44, 45>,
    <29, 46, 30>,
    <29, 45, 46>,
    <30, 47, 31>,
    <30, 46, 47>,
    <31, 32, 16>,
    <31, 47, 32>,
    <47, 48, 32>,
    <32, 48, 33>,
    <48, 49, 33>,
    <48, 56, 49>,
    <33, 49, 34>,
    <34, 49, 35>,
    <49, 50, 35>,
    <49, 56, 50>,
    <35, 50, 36>,
    <36, 50, 37>,
    <50, 51, 37>,
    <50, 56, 51>,
    <37, 51, 38>,
    <38, 51, 39>,
    <51, 52, 39>,
    <51, 56, 52>,
    <39, 52, 40>,
    <40, 52, 41>,
    <52, 53, 41>,
    <52, 56, 53>,
    <41, 53, 42>,
    <42, 53, 43>,
    <53, 54, 43>,
    <53, 56, 54>,
    <43, 54, 44>,
    <44, 54, 45>,
    <54, 55, 45>,
    <54, 56, 55>,
    <45, 55, 46>,
    <46, 55, 47>,
    <55, 48, 47>,
    <55, 56, 48>
  }
  inside_vector <0, 0, 1>
}
// END diamond mesh
object {
  Diamond_Mesh
  Dielectric(rgbt <1, 1, 1, 1 - R_Diamond>, R_Diamond, 800)
  interior { ior 2.417 }
}

// The stack: glass, then [materials.ice_ball] (ior 1.31, reflective 0.018, transparency
// 0.982), then [materials.amber] (ior 1.66, reflective 0.0615, transparency
// [0.86, 0.6, 0.26]: the filter colour). The backs of the glass ball inside the ice ball and
// of the ice ball inside the glass ball are clear; the amber ball and the ice ball's back
// inside it are not, because there more of glint's rays meet a real interface (README.md).
#declare Glass_Ball = sphere { <1.45, 0.75, 0.8>, 0.75 }
#declare Ice_Ball = sphere { <1.38, 1.7, 0.74>, 0.5 }
#declare Ice_Pigment = pigment { rgbt <1, 1, 1, 0.982> }
object {
  Glass_Ball
  Dielectric_Overlapping(Glass_Pigment, R_Glass, 300, Ice_Ball)
  interior { ior 1.51 }
  no_shadow
}
Shadow_Of(Glass_Ball, Glass_Pigment, R_Glass, 300)
object {
  Ice_Ball
  Dielectric_Overlapping(Ice_Pigment, 0.018, 300, Glass_Ball)
  interior { ior 1.31 }
  no_shadow
}
Shadow_Of(Ice_Ball, Ice_Pigment, 0.018, 300)
sphere {
  <1.5, 2.32, 0.7>, 0.33
  Dielectric(rgbf <0.86, 0.6, 0.26, 1>, 0.0615, 300)
  interior { ior 1.66 }
}
