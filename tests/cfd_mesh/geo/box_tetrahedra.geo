// A 2 x 1 x 1 box of tetrahedra: x ends are far field, the rest slip walls.
SetFactory("OpenCASCADE");
If (!Exists(h))
  h = 0.25;
EndIf
Box(1) = {0, 0, 0, 2, 1, 1};
Physical Volume("air") = {1};
ends() = Surface In BoundingBox {-0.1, -0.1, -0.1, 0.1, 1.1, 1.1};
ends() += Surface In BoundingBox {1.9, -0.1, -0.1, 2.1, 1.1, 1.1};
all() = Boundary{ Volume{1}; };
Physical Surface("ends") = ends();
Physical Surface("walls") = {};
For i In {0:#all()-1}
  If (all(i) != ends(0) && all(i) != ends(1))
    Physical Surface("walls") += all(i);
  EndIf
EndFor
Mesh.MeshSizeMax = h;
Mesh.MeshSizeMin = h;
