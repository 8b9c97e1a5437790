// A box [-1,1]^3 of tetrahedra with three cylindrical rotor zones inside, conforming at the
// start (the zones are separated in code): a coaxial pair along z at (-0.4, 0) (rotor_0 below,
// rotor_1 above, touching at z = 0) and rotor_2 with its axis along y at (0.45, *, 0.1).
SetFactory("OpenCASCADE");
If (!Exists(h))
  h = 0.3;
EndIf
If (!Exists(hr))
  hr = 0.15;
EndIf
Box(1) = {-1, -1, -1, 2, 2, 2};
Cylinder(2) = {-0.4, 0, -0.35, 0, 0, 0.35, 0.3};
Cylinder(3) = {-0.4, 0, 0, 0, 0, 0.35, 0.3};
Cylinder(4) = {0.45, -0.2, 0.1, 0, 0.4, 0, 0.28};
BooleanFragments{ Volume{1}; Delete; }{ Volume{2, 3, 4}; Delete; }
e = 1e-3;
r0() = Volume In BoundingBox {-0.7 - e, -0.3 - e, -0.35 - e, -0.1 + e, 0.3 + e, 0 + e};
r1() = Volume In BoundingBox {-0.7 - e, -0.3 - e, 0 - e, -0.1 + e, 0.3 + e, 0.35 + e};
r2() = Volume In BoundingBox {0.17 - e, -0.2 - e, -0.18 - e, 0.73 + e, 0.2 + e, 0.38 + e};
all() = Volume In BoundingBox {-1 - e, -1 - e, -1 - e, 1 + e, 1 + e, 1 + e};
outer() = all();
outer() -= {r0(), r1(), r2()};
Physical Volume("fuselage_zone") = {outer()};
Physical Volume("rotor_0") = {r0()};
Physical Volume("rotor_1") = {r1()};
Physical Volume("rotor_2") = {r2()};
s0() = Boundary{ Volume{r0()}; };
s1() = Boundary{ Volume{r1()}; };
s2() = Boundary{ Volume{r2()}; };
common() = Surface In BoundingBox {-0.7 - e, -0.3 - e, -e, -0.1 + e, 0.3 + e, e};
s0() -= common();
s1() -= common();
Physical Surface("interface_rotor_0") = {s0()};
Physical Surface("interface_rotor_1") = {s1()};
Physical Surface("interface_rotor_0_rotor_1") = {common()};
Physical Surface("interface_rotor_2") = {s2()};
Physical Surface("outer") = Surface In BoundingBox {-1 - e, -1 - e, -1 - e, 1 + e, 1 + e, 1 + e};
Physical Surface("outer") -= {s0(), s1(), s2(), common()};
Mesh.MeshSizeMax = h;
Mesh.MeshSizeMin = hr;
Field[1] = Distance;
Field[1].SurfacesList = {s0(), s1(), s2(), common()};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = hr;
Field[2].SizeMax = h;
Field[2].DistMin = 0.05;
Field[2].DistMax = 0.4;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
