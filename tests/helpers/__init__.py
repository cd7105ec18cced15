"""What several test modules (and the fuzzy benchmark) share: small hand-made worlds
(``worlds``), the configs of ``conf/`` as the tests enumerate them (``configs``), the recipe
smoke tests' task (``recipes``), the scikit-fuzzy reference (``skfuzzy_reference``), and
commands run as a user runs them (``commands``)."""
