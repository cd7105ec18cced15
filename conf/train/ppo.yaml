# Stable-Baselines3 PPO, one policy shared by every robot (each robot is a slot of the VecEnv).
algorithm: ppo
learning_rate: 0.0003
n_steps: 512                     # steps per slot per rollout: 512 x n_envs x robots agent-steps
batch_size: 256                  # minibatch (agent-steps)
n_epochs: 10
gamma: 0.99                      # discount per 0.1 s control step (a 10 s horizon)
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
vf_coef: 0.5
max_grad_norm: 0.5
net_arch: [64, 64]               # hidden layers of the policy and of the value function
normalize:                       # SB3 VecNormalize on top of normalize_obs; its running statistics
  norm_obs: true                 # are saved with the policy and applied by agent=learned
  norm_reward: true
  clip_obs: 10.0
torch_threads: null              # torch threads: null = 1 (faster for this small network), or
                                 # torch's own when OMP_NUM_THREADS is set
