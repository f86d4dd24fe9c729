<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="crosswalk_199" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-2921.528,-6922.894 -2919.264,-6930.14 -2923.082,-6931.332 -2925.346,-6924.087 -2921.528,-6922.894"/>
    <poly id="crosswalk_200" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-2913.619,-6912.663 -2920.332,-6916.207 -2922.199,-6912.669 -2915.487,-6909.125 -2913.619,-6912.663"/>
</additional>
