<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="crosswalk_326" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-5203.677,7059.74 -5199.44,7054.194 -5202.618,7051.766 -5206.855,7057.311 -5203.677,7059.74"/>
    <poly id="crosswalk_327" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-5185.804,7054.94 -5182.218,7060.927 -5178.786,7058.872 -5182.372,7052.885 -5185.804,7054.94"/>
    <poly id="crosswalk_328" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-5182.633,7067.328 -5186.989,7072.78 -5183.864,7075.277 -5179.508,7069.824 -5182.633,7067.328"/>
    <poly id="crosswalk_329" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="-5199.162,7071.849 -5203.15,7066.122 -5206.433,7068.409 -5202.444,7074.135 -5199.162,7071.849"/>
</additional>
