# The paper's experiments, ours beside its numbers: `python -m experiments.reproduce`.
# The reproduction is a set of sweeps (experiments.sweep), each a part below run into its own
# folder <results>/reproduce/<timestamp>_<pid>/<part>/ with its tables and figures; when all
# have ended, experiments/reproduce.py writes report.md in the top folder: the claims table,
# the reading ablation, Fig. 18's sim-versus-real deviation, the robustness checks, Table 3's
# mover speeds and our numbers beside conf/paper/<paper>.yaml. Every command-line override
# (e.g. `seeds=10`, `hydra/launcher=basic`) goes to every part.
name: reproduce                  # results/<name>/<timestamp>_<pid>/
paper: numbers                   # the paper's numbers and claims: conf/paper/<this>.yaml
parts:                           # part name: the overrides of its sweep (conf/experiment)
  ablation: [experiment=readings]             # every reading x front, side x fuzzy, basic
  fields: [experiment=paper_fig8, "reading=paper,previous"]   # Fig. 8: 20 and 30 obstacles
  fig18: [experiment=fig18]                   # sim and real twins of every front and side seed
  table3: [experiment=table3]                 # Table 3's mover speeds, 20-50 cm/s
  robust_start: [experiment=robust_start]     # reading=paper, start moved +-0.15 m sideways
  robust_speed: [experiment=robust_speed]     # reading=paper, mover at 2 and 5 cm/s
readings: [paper, previous]      # the readings the claims table gives a verdict under
