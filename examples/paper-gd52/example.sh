# A Class III paper model: the chiral GD(5,2) sphere, radius 120 mm, as a net with tabs on
# US letter sheets.
"$GEODOME" build gd 5 2 --radius 120mm --hub-style none --sheet 8.5x11in --tabs -o paper
