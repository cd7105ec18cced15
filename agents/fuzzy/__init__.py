"""The paper's Mamdani fuzzy planner (Guo, Li, Guo 2020, Sec. 3.1): exact, compiled, batched.

>>> from agents.fuzzy import RuleBase, infer_one
>>> theta_rad, step = infer_one(0.8, 0.8, 0.0, RuleBase.from_yaml())  # nothing near, target ahead
>>> round(theta_rad, 9), round(step, 3)
(0.0, 5.0)

Conventions (SI in, SI out, the paper's units inside) are in :mod:`agents.fuzzy.inference`;
the rule tables in ``conf/fuzzy/rules.yaml``; the precomputed variant in
:mod:`agents.fuzzy.table`.
"""

from agents.fuzzy.inference import default_rules, infer, infer_one
from agents.fuzzy.rulebase import COMBINE_MODES, RuleBase, table_names
from agents.fuzzy.table import ResponseTable

__all__ = [
    "COMBINE_MODES",
    "ResponseTable",
    "RuleBase",
    "default_rules",
    "infer",
    "infer_one",
    "table_names",
]
