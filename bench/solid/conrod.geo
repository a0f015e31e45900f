// A connecting rod for the solid benchmark (bench/solid_modes.sh): big end (bore 40 mm) and
// small end (bore 18 mm) 150 mm apart joined by a shank of 16 mm x 12 mm; 10-node tetrahedra of
// size h (the benchmark sets h for ~30k, 100k and 300k dofs).
SetFactory("OpenCASCADE");
DefineConstant[ h = 0.004 ];
L = 0.150; t = 0.020; R1 = 0.032; r1 = 0.020; R2 = 0.016; r2 = 0.009; w = 0.016; ts = 0.012;
Cylinder(1) = {0, 0, -t/2, 0, 0, t, R1};
Cylinder(2) = {L, 0, -t/2, 0, 0, t, R2};
Box(3) = {0, -w/2, -ts/2, L, w, ts};
Cylinder(4) = {0, 0, -t, 0, 0, 2*t, r1};
Cylinder(5) = {L, 0, -t, 0, 0, 2*t, r2};
BooleanUnion(6) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
BooleanDifference(7) = { Volume{6}; Delete; }{ Volume{4, 5}; Delete; };
e = 1e-6;
big[] = Surface In BoundingBox{-r1 - e, -r1 - e, -t, r1 + e, r1 + e, t};
small[] = Surface In BoundingBox{L - r2 - e, -r2 - e, -t, L + r2 + e, r2 + e, t};
Physical Surface("BIG_BORE") = {big[]};
Physical Surface("SMALL_BORE") = {small[]};
Physical Volume("ROD") = {7};
Mesh.ElementOrder = 2;
Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
Mesh.MshFileVersion = 4.1;
