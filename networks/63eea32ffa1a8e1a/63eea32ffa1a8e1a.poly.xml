<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="crosswalk_312" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-3987.453,8082.981 -3983.376,8077.543 -3986.576,8075.143 -3990.653,8080.581 -3987.453,8082.981"/>
    <poly id="crosswalk_313" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-3973.981,8077.77 -3955.384,8092.604 -3952.89,8089.477 -3971.487,8074.643 -3973.981,8077.77"/>
    <poly id="crosswalk_314" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-3955.097,8098.169 -3959.028,8103.713 -3955.765,8106.027 -3951.834,8100.483 -3955.097,8098.169"/>
    <poly id="crosswalk_315" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-3969.353,8103.98 -3987.207,8088.26 -3989.851,8091.262 -3971.997,8106.982 -3969.353,8103.98"/>
</additional>
