# The bundled demo route (2.63 km): `halftruck road compose demo_route.spec --out demo_route.csv`.
# Speed bumps, potholes, ISO 8608 stretches and the measured Belgian-block track between level road.
spacing 0.05
flat 200
iso8608 A 400 1
flat 200
bump 0.06 10                # a gentle 6 cm hump, 10 m long
flat 250
bump 0.08 3.5               # a speed bump
flat 250
pothole 0.04 1.2 0.3        # a 4 cm pothole
flat 250
file ../roads/belgian_block_track.csv envelope-m=0.25   # 10 m of Belgian block (cobblestones)
flat 250
iso8608 B 300 2
flat 300
trapezoid 0.05 6 1.5        # a plateau, 5 cm
flat 200
