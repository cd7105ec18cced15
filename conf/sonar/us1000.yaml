# Four US1000-21A ultrasonic rangers on the hull ring (Sec. 2.3, 3.2). The paper gives the layout,
# the 0.8 m range and the 100 ms read interval; no public datasheet of the US1000-21A was found,
# so the beam, blind zone, incidence and noise values below are typical of small 40 kHz rangers
# (HC-SR04 / US-100 class) and are our choice, not the paper's.
mount_deg: [90.0, 30.0, -30.0, -90.0]   # L1 left, L2 front-left, R1 front-right, R2 right; from the bow, CCW positive
max_range_m: 0.8                 # detection range (Sec. 3.2); a reading of max_range_m means no echo
min_range_m: 0.02                # blind zone: a nearer echo reads as min_range_m (typical 2 cm)
aperture_deg: 60.0               # full beam width, cast as a fan of rays; the first echo wins. 40 kHz
                                 # open transducers spread 50-80 deg at -6 dB; 60 deg makes the two front
                                 # beams (+-30 deg) meet on the bow, so nothing ahead is unseen
rays: 7                          # rays per beam across the aperture (10 deg apart)
max_incidence_deg: null          # echo lost when the surface is hit more obliquely than this; null = always echoes
noise_std_m: 0.0                 # Gaussian range noise (1 sigma); e.g. 0.005 for a realistic ranger
dropout_prob: 0.0                # chance that a reading is lost (reads max_range_m); e.g. 0.02
period_s: 0.1                    # update interval, sample-and-hold in between (Sec. 2.3)
crosstalk: false                 # hear other robots' pings as echoes (sandbox/sensing/crosstalk.py)
ping: same                       # when the robots ping in each period: same (all at once) | random
                                 # (a phase per robot and episode) | slots (never overlapping)
sound_speed_m_s: 1500.0          # speed of sound in water (m/s): a ping's travel time
