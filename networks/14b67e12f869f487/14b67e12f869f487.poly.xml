<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="crosswalk_254" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="8630.609,2089.218 8635.152,2076.572 8631.388,2075.22 8626.844,2087.865 8630.609,2089.218"/>
    <poly id="crosswalk_255" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="8641.509,2073.759 8648.188,2074.484 8648.62,2070.507 8641.94,2069.783 8641.509,2073.759"/>
    <poly id="crosswalk_256" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="8652.75,2082.202 8649.32,2095.194 8653.188,2096.215 8656.617,2083.223 8652.75,2082.202"/>
</additional>
