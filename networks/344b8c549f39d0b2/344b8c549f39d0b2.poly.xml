<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="crosswalk_122" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="7954.376,-4577.887 7960.638,-4590.265 7957.069,-4592.071 7950.807,-4579.693 7954.376,-4577.887"/>
    <poly id="crosswalk_123" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="7968.879,-4590.58 7975.121,-4587.556 7976.865,-4591.155 7970.623,-4594.179 7968.879,-4590.58"/>
    <poly id="crosswalk_124" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="7977.47,-4582.068 7971.654,-4569.475 7975.285,-4567.798 7981.101,-4580.391 7977.47,-4582.068"/>
    <poly id="crosswalk_125" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="7961.838,-4567.084 7956.459,-4571.462 7953.934,-4568.36 7959.312,-4563.982 7961.838,-4567.084"/>
</additional>
