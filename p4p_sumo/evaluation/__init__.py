"""What a run and a data set are scored by: the closed-loop metrics (``metrics``), how realistic
the other agents were (``realism``), per-step conflict details for the step log
(``step_details``), and the scenario conflict categories of the paper's Table I
(``conflict_categories``)."""
