# A bolted-plate conduit dome: 2V 1/2, radius 1.5 m, flattened-conduit struts bolted to
# plate hubs with 6 mm holes, and a cutting plan from 3 m (10 ft) sticks.
"$GEODOME" build gd 2 0 --cut 1/2 --radius 1.5m --hub-style plate --bolt-hole 6mm --stock 3m \
  --saw-kerf 3mm -o conduit
