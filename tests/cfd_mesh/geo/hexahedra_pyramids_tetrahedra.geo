// A layer of hexahedra [0,1]^2 x [0,0.25] under an unstructured block [0,1]^2 x [0.25,1]:
// Gmsh joins the hexahedra's quadrangles to the tetrahedra with pyramids.
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Transfinite Curve {1:4} = 5;
Transfinite Surface {1};
Recombine Surface {1};
layer[] = Extrude {0, 0, 0.25} { Surface{1}; Layers{2}; Recombine; };
block[] = Extrude {0, 0, 0.75} { Surface{layer[0]}; };
Physical Volume("layer") = {layer[1]};
Physical Volume("block") = {block[1]};
Physical Surface("wall") = {1};
Physical Surface("far") = {block[0], layer[2], layer[3], layer[4], layer[5], block[2], block[3], block[4], block[5]};
Mesh.MeshSizeMax = 0.25;
