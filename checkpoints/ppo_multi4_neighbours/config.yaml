env:
  control_period_s: 0.1
  substeps: 5
  collision_slop_m: 0.001
  solver_iterations: 20
  forcing: batched
  max_time_s: null
  arrival_tolerance_m: 0.05
  terminate_on_collision: false
  normalize_obs: true
  reward:
    progress_per_m: 10.0
    contact: -50
    arrival: 10.0
    time_per_s: -0.1
    in_contact_per_s: -5
    clearance_per_s: 0.0
    clearance_margin_m: 0.1
robot:
  radius_m: 0.155
  mass_kg: 3.58
  added_mass_kg: 4.09
  inertia_kgm2: 0.0075
  added_inertia_kgm2: 0.0629
  linear_damping_ns_per_m: 9.78
  yaw_damping_nms: 1.22
  quadratic_damping_ns2_per_m2: 0.0
  quadratic_yaw_damping_nms2: 0.0
  n_jets: 4
  jet_thrust_n: 0.2445
  yaw_arm_m: 0.7895
  friction: 0.3
  elasticity: 0.2
sonar:
  mount_deg:
  - 90.0
  - 30.0
  - -30.0
  - -90.0
  max_range_m: 0.8
  min_range_m: 0.02
  aperture_deg: 60.0
  rays: 7
  max_incidence_deg: null
  noise_std_m: 0.0
  dropout_prob: 0.0
  period_s: 0.1
sensor:
  sonar: {}
  neighbours:
    _target_: sandbox.neighbours.Neighbours
    slots: 3
    range_m: 1.5
scenario:
  name: multi
  builder: ring
  robots: 4
  ring_radius_m: 1.4
  tank_margin_m: 0.6
  obstacles: 6
  field:
    size_range_m:
    - 0.06
    - 0.15
    rect_fraction: 0.3
    min_gap_m: 0.1
    wall_gap_m: 0.05
    keepout_m: 0.4
    max_layouts: 50
  movers:
  - start:
    - 0.4
    - 2.0
    motion: shuttle
    a:
    - 0.4
    - 2.0
    b:
    - 3.6
    - 2.0
    radius_m: 0.155
  obstacle_speed: 0.1
  max_time_s: 180.0
  current:
    speed_m_s: 0.0
    heading_deg: 0.0
train:
  algorithm: ppo
  learning_rate: 2.5e-05
  n_steps: 512
  batch_size: 512
  n_epochs: 5
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  net_arch:
  - 64
  - 64
  normalize:
    norm_obs: true
    norm_reward: true
    clip_obs: 10.0
  torch_threads: null
name: train
steps: 6291456
seed: 0
n_envs: 8
n_procs: 1
log_every: 262144
init: checkpoints/ppo_multi4_neighbours/stage3
robots: 4
obstacles: null
obstacle_speed: null
target: null
start: null
