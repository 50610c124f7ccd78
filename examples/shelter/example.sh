# A walk-in shelter: a 3V 5/8 dome of radius 3 m on a 0.6 m riser wall, with a 2 m door
# and its anchor plan; checked under self-weight and 1 kPa of snow in 1" EMT (3/4" EMT fails at the door).
"$GEODOME" build gd 3 0 --cut 5/8 --radius 3m --riser 0.6m --door 2m --strut-diameter 29.54mm \
  --section emt-1 --material steel --load self+snow=1kPa -o shelter
