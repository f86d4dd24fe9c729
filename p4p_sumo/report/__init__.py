"""Reports of a comparison (``p4p-sumo compare``): the paper's Tables II and III per
predictor with bootstrap intervals (``tables``, ``bootstrap``) and the plots (``plots``)."""
