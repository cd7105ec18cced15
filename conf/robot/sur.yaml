# The spherical underwater robot (SUR) in the horizontal plane: Guo, Li, Guo (2020), Sec. 2.1-2.2.
# Eq. 8 with the parameters of Eq. 10-12. SI units throughout.
radius_m: 0.155                  # hull radius R_r; the sonar ring sits on it (Sec. 2.3)
mass_kg: 3.58                    # rigid mass m (Eq. 11)
added_mass_kg: 4.09              # -X_u' = -Y_v', isotropic for a sphere (Eq. 10)
inertia_kgm2: 0.0075             # yaw inertia I_z (Eq. 11)
added_inertia_kgm2: 0.0629       # -N_r' (Eq. 10; the S-function's -4.09 is a typo)
linear_damping_ns_per_m: 9.78    # -X_u = -Y_v (Eq. 12)
yaw_damping_nms: 1.22            # -N_r (Eq. 12; the S-function's -9.78 is a typo)
quadratic_damping_ns2_per_m2: 0.0  # -X_u|u| = -Y_v|v| (Eq. 6); zero in the S-function
quadratic_yaw_damping_nms2: 0.0    # -N_r|r| (Eq. 6); zero in the S-function
# Water-jet actuation (Eq. 7): surge force X and yaw moment N are saturated at
#   X_max = n_jets * jet_thrust_n          and   N_max = X_max * yaw_arm_m.
# The paper's 0.2 N per jet (Table 4) gives X_max = 0.8 N and a top speed of 8.2 cm/s; the
# default 0.2445 N per jet gives X_max = 0.978 N = 9.78 N s/m x 0.10 m/s, the paper's stated
# 10 cm/s top speed (Sec. 2.3). Set jet_thrust_n=0.2 for the Table 4 reading.
n_jets: 4
jet_thrust_n: 0.2445             # thrust of one jet at full power (N)
# Effective lever arm of the differential thrust, not a geometric one: chosen so that at top
# speed the steady turning radius u_max / r_max equals the paper's R = 0.158 m (Eq. 13-14):
#   r_max = N_max / 1.22 = 0.1 / 0.158 rad/s  ->  N_max = 0.772 N m  ->  arm = 0.772 / 0.978.
yaw_arm_m: 0.7895
# Contact material of the hull.
friction: 0.3
elasticity: 0.2
