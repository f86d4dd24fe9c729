<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="crosswalk_264" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="5260.039,-6664.02 5262.05,-6671.069 5258.204,-6672.166 5256.192,-6665.117 5260.039,-6664.02"/>
    <poly id="crosswalk_265" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="5269.823,-6676.052 5290.616,-6668.889 5291.918,-6672.671 5271.126,-6679.834 5269.823,-6676.052"/>
    <poly id="crosswalk_266" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="5294.235,-6663.718 5292.978,-6656.496 5296.919,-6655.81 5298.176,-6663.032 5294.235,-6663.718"/>
    <poly id="crosswalk_267" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="5285.344,-6652.022 5264.138,-6657.847 5263.079,-6653.99 5284.285,-6648.165 5285.344,-6652.022"/>
</additional>
