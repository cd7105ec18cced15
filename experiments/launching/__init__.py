"""The launching machinery: a job's folder and resume (``job``), the checks before a sweep
(``preflight``), the fork pool and Ctrl-C handling (``pool``, ``interrupts``), the progress file,
exit statuses and one-line errors (``progress``, ``cli``), the end-of-sweep tables
(``aggregate``) and the kernels' warm-up (``warmup``)."""
