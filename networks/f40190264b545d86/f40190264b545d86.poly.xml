<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="crosswalk_260" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-7599.131,7690.169 -7594.606,7674.023 -7598.458,7672.944 -7602.982,7689.089 -7599.131,7690.169"/>
    <poly id="crosswalk_261" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-7585.91,7671.386 -7579.617,7673.705 -7578.234,7669.951 -7584.528,7667.633 -7585.91,7671.386"/>
    <poly id="crosswalk_262" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-7577.863,7682.249 -7582.481,7698.368 -7578.636,7699.47 -7574.017,7683.351 -7577.863,7682.249"/>
    <poly id="crosswalk_263" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-7588.597,7700.664 -7595.027,7698.757 -7596.164,7702.591 -7589.734,7704.499 -7588.597,7700.664"/>
</additional>
