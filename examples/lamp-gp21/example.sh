# A laser-cut panel lamp: the Goldberg polyhedron GP(2,1), radius 150 mm, 3 mm panels,
# on 600 x 400 mm sheets with a 0.15 mm kerf, and a foldable net with glue tabs.
"$GEODOME" build gp 2 1 --radius 150mm --hub-style none --panel-thickness 3mm --kerf 0.15mm \
  --tabs -o lamp
