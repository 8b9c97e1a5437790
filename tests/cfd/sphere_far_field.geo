// A sphere of radius 0.5 (the body, a slip wall) inside a far-field sphere of radius 5, for
// the potential-flow check of the Euler solver. Size h(r) = min(h0 + g (r - 0.5), hmax).
SetFactory("OpenCASCADE");
If (!Exists(h0))
  h0 = 0.07;
EndIf
g = 0.3; hmax = 1.2;
Sphere(1) = {0, 0, 0, 5};
Sphere(2) = {0, 0, 0, 0.5};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };

bodyS() = {};
farS() = {};
surfs() = Boundary{ Volume{3}; };
For i In {0:#surfs()-1}
  bb() = BoundingBox Surface{ surfs(i) };
  If (bb(3) > 2)
    farS() += surfs(i);
  Else
    bodyS() += surfs(i);
  EndIf
EndFor
Physical Surface("body") = bodyS();
Physical Surface("farfield") = farS();
Physical Volume("fluid") = {3};

Field[1] = MathEval;
Field[1].F = Sprintf("Min(%g + %g*(Sqrt(x*x + y*y + z*z) - 0.5), %g)", h0, g, hmax);
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;
Mesh.Algorithm3D = 1;
Mesh.Optimize = 1;
