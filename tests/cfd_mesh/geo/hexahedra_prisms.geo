// Two extruded blocks side by side, conforming at x = 1: [0,1]x[0,1] of 4 x 4 quadrangles
// extruded into hexahedra ("hexa" zone) and [1,2]x[0,1] of 4 x 4 x 2 triangles extruded into
// prisms ("prism" zone), both in 3 layers of height 1/3 along z.
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Point(5) = {2, 0, 0}; Point(6) = {2, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {2, 5}; Line(6) = {5, 6}; Line(7) = {6, 3};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Curve Loop(2) = {5, 6, 7, -2}; Plane Surface(2) = {2};
Transfinite Curve {1:7} = 5;
Transfinite Surface {1} = {1, 2, 3, 4};
Transfinite Surface {2} = {2, 5, 6, 3};
Recombine Surface {1};
hexa[] = Extrude {0, 0, 1} { Surface{1}; Layers{3}; Recombine; };
prism[] = Extrude {0, 0, 1} { Surface{2}; Layers{3}; Recombine; };
Physical Volume("hexa") = {hexa[1]};
Physical Volume("prism") = {prism[1]};
Physical Surface("bottom") = {1, 2};
Physical Surface("top") = {hexa[0], prism[0]};
Physical Surface("sides") = {hexa[2], hexa[4], hexa[5], prism[2], prism[3], prism[4]};
