# A 3V 5/8 hub-and-strut dome, radius 2 m, for 21.3 mm (1/2" water pipe) struts: its
# OpenSCAD project, cut list, assembly map and anchor plan. Add --stl to render the hubs.
"$GEODOME" build gd 3 0 --cut 5/8 --radius 2m --strut-diameter 21.3mm -o dome
"$GEODOME" info gd 3 0 --cut 5/8 --radius 2m --csv dome/csv
