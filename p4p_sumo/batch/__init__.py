"""Many closed-loop runs: the jobs of a comparison, where they run, and where results go.

libsumo holds one simulation per process and a run can take its process down (a segfault in
SUMO, a predictor calling ``os._exit``), so no run ever happens in the process that owns the
batch. The modules, one concept each:

- ``jobs``: what one run is (``RunKey``, ``Job``) and the settings every run of a batch shares
  (``BatchSettings``);
- ``worker``: the code that runs *inside* a worker process: one job in, one result row out,
  Python errors turned into failed rows;
- ``local_pool``: the default backend, long-lived spawned worker processes, one run at a time
  each, with per-run timeouts and crash detection;
- ``isolated``: one job in a fresh child process (what a Ray task runs, so a crash or a
  timeout is a failed row there too);
- ``ray_backend``: the same jobs as Ray tasks;
- ``results``: the append-only ``results.jsonl`` store and the resume rule.
"""
