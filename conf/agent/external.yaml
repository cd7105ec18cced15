# A controller from your own package: agent=external agent._target_=my_pkg.MyController
# (any further keys: +agent.my_gain=2). It needs reset(seed) and act(observation) -> action.
_target_: ???
label: external
