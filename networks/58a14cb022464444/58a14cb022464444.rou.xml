<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="cyc_bicycle_1.65x0.73" vClass="bicycle" length="1.65" width="0.73" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.68x0.63" vClass="bicycle" length="1.68" width="0.63" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.72x0.83" vClass="bicycle" length="1.72" width="0.83" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.74x0.75" vClass="bicycle" length="1.74" width="0.75" minGap="0.5" guiShape="bicycle"/>
    <vType id="cyc_bicycle_1.77x0.61" vClass="bicycle" length="1.77" width="0.61" minGap="0.5" guiShape="bicycle"/>
    <vType id="veh_passenger_4.10x2.07" vClass="passenger" length="4.10" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.13x1.87" vClass="passenger" length="4.13" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.16x1.94" vClass="passenger" length="4.16" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.16x2.11" vClass="passenger" length="4.16" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.17x1.95" vClass="passenger" length="4.17" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.19x1.85" vClass="passenger" length="4.19" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.19x1.92" vClass="passenger" length="4.19" width="1.92" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.20x1.86" vClass="passenger" length="4.20" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.20x2.09" vClass="passenger" length="4.20" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.21x2.08" vClass="passenger" length="4.21" width="2.08" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.22x1.94" vClass="passenger" length="4.22" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.26x1.88" vClass="passenger" length="4.26" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.26x1.97" vClass="passenger" length="4.26" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.27x2.05" vClass="passenger" length="4.27" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.27x2.14" vClass="passenger" length="4.27" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.28x1.88" vClass="passenger" length="4.28" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.29x1.88" vClass="passenger" length="4.29" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.29x1.90" vClass="passenger" length="4.29" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.29x2.04" vClass="passenger" length="4.29" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.29x2.06" vClass="passenger" length="4.29" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.30x1.80" vClass="passenger" length="4.30" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.30x1.84" vClass="passenger" length="4.30" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.30x2.09" vClass="passenger" length="4.30" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.31x1.91" vClass="passenger" length="4.31" width="1.91" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.31x2.02" vClass="passenger" length="4.31" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.33x1.97" vClass="passenger" length="4.33" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.33x2.07" vClass="passenger" length="4.33" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.34x2.14" vClass="passenger" length="4.34" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.35x1.82" vClass="passenger" length="4.35" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.35x2.05" vClass="passenger" length="4.35" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.36x1.86" vClass="passenger" length="4.36" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.36x1.98" vClass="passenger" length="4.36" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.36x2.11" vClass="passenger" length="4.36" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.37x1.81" vClass="passenger" length="4.37" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.37x2.13" vClass="passenger" length="4.37" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.39x1.86" vClass="passenger" length="4.39" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.39x1.89" vClass="passenger" length="4.39" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.43x1.83" vClass="passenger" length="4.43" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.43x2.02" vClass="passenger" length="4.43" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.48x1.93" vClass="passenger" length="4.48" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.48x2.03" vClass="passenger" length="4.48" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.51x1.89" vClass="passenger" length="4.51" width="1.89" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.53x1.98" vClass="passenger" length="4.53" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.54x2.12" vClass="passenger" length="4.54" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.55x1.88" vClass="passenger" length="4.55" width="1.88" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.55x1.97" vClass="passenger" length="4.55" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.55x2.14" vClass="passenger" length="4.55" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.57x2.11" vClass="passenger" length="4.57" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.58x2.07" vClass="passenger" length="4.58" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.61x1.96" vClass="passenger" length="4.61" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.63x2.10" vClass="passenger" length="4.63" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.65x2.03" vClass="passenger" length="4.65" width="2.03" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.65x2.13" vClass="passenger" length="4.65" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.66x1.83" vClass="passenger" length="4.66" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.66x1.97" vClass="passenger" length="4.66" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.67x2.02" vClass="passenger" length="4.67" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.69x1.82" vClass="passenger" length="4.69" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.71x1.85" vClass="passenger" length="4.71" width="1.85" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.72x2.00" vClass="passenger" length="4.72" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.73x1.87" vClass="passenger" length="4.73" width="1.87" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.74x2.14" vClass="passenger" length="4.74" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.75x2.14" vClass="passenger" length="4.75" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.76x2.07" vClass="passenger" length="4.76" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.77x2.06" vClass="passenger" length="4.77" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.80x1.84" vClass="passenger" length="4.80" width="1.84" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.81x1.96" vClass="passenger" length="4.81" width="1.96" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.81x2.09" vClass="passenger" length="4.81" width="2.09" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.86x1.95" vClass="passenger" length="4.86" width="1.95" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.87x1.82" vClass="passenger" length="4.87" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.87x1.93" vClass="passenger" length="4.87" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.87x2.02" vClass="passenger" length="4.87" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.88x1.86" vClass="passenger" length="4.88" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.88x2.04" vClass="passenger" length="4.88" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.89x1.82" vClass="passenger" length="4.89" width="1.82" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.90x1.98" vClass="passenger" length="4.90" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.91x2.06" vClass="passenger" length="4.91" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.94x2.01" vClass="passenger" length="4.94" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.95x1.80" vClass="passenger" length="4.95" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.96x2.11" vClass="passenger" length="4.96" width="2.11" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_4.96x2.15" vClass="passenger" length="4.96" width="2.15" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.00x2.12" vClass="passenger" length="5.00" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.02x2.13" vClass="passenger" length="5.02" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.06x2.04" vClass="passenger" length="5.06" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.12x1.97" vClass="passenger" length="5.12" width="1.97" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.14x2.02" vClass="passenger" length="5.14" width="2.02" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.16x1.81" vClass="passenger" length="5.16" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.20x1.86" vClass="passenger" length="5.20" width="1.86" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.20x2.04" vClass="passenger" length="5.20" width="2.04" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.22x2.06" vClass="passenger" length="5.22" width="2.06" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.24x2.05" vClass="passenger" length="5.24" width="2.05" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.24x2.14" vClass="passenger" length="5.24" width="2.14" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.25x2.07" vClass="passenger" length="5.25" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.25x2.12" vClass="passenger" length="5.25" width="2.12" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.29x1.80" vClass="passenger" length="5.29" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.29x1.98" vClass="passenger" length="5.29" width="1.98" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.29x2.13" vClass="passenger" length="5.29" width="2.13" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.30x1.93" vClass="passenger" length="5.30" width="1.93" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.31x1.94" vClass="passenger" length="5.31" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.31x2.01" vClass="passenger" length="5.31" width="2.01" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.32x1.90" vClass="passenger" length="5.32" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.33x2.00" vClass="passenger" length="5.33" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.33x2.07" vClass="passenger" length="5.33" width="2.07" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.35x1.83" vClass="passenger" length="5.35" width="1.83" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.35x1.94" vClass="passenger" length="5.35" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.36x1.80" vClass="passenger" length="5.36" width="1.80" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.36x2.00" vClass="passenger" length="5.36" width="2.00" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.36x2.10" vClass="passenger" length="5.36" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.37x1.94" vClass="passenger" length="5.37" width="1.94" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.38x2.10" vClass="passenger" length="5.38" width="2.10" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.40x1.81" vClass="passenger" length="5.40" width="1.81" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_5.40x1.90" vClass="passenger" length="5.40" width="1.90" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_6.38x2.40" vClass="passenger" length="6.38" width="2.40" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.33x2.52" vClass="passenger" length="7.33" width="2.52" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_7.69x2.44" vClass="passenger" length="7.69" width="2.44" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.05x2.34" vClass="passenger" length="8.05" width="2.34" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_8.11x2.51" vClass="passenger" length="8.11" width="2.51" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_9.15x2.58" vClass="passenger" length="9.15" width="2.58" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_9.32x2.39" vClass="passenger" length="9.32" width="2.39" minGap="0.5" guiShape="passenger"/>
    <vType id="veh_passenger_9.37x2.60" vClass="passenger" length="9.37" width="2.60" minGap="0.5" guiShape="passenger"/>
    <vehicle id="35" type="veh_passenger_4.96x2.11" depart="0.0" departLane="0" departPos="55.71" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="0"/>
    </vehicle>
    <vehicle id="330" type="veh_passenger_4.71x1.85" depart="0.0" departLane="0" departPos="20.73" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="3"/>
    </vehicle>
    <vehicle id="343" type="veh_passenger_9.37x2.60" depart="0.0" departLane="0" departPos="14.79" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="4"/>
    </vehicle>
    <vehicle id="388" type="veh_passenger_4.34x2.14" depart="0.0" departLane="0" departPos="44.86" departSpeed="13.30">
        <route edges="209 198"/>
        <param key="womd_track_index" value="5"/>
    </vehicle>
    <vehicle id="431" type="veh_passenger_4.66x1.97" depart="0.0" departLane="0" departPos="74.17" departSpeed="22.35">
        <route edges="200 193"/>
        <param key="womd_track_index" value="6"/>
    </vehicle>
    <vehicle id="464" type="veh_passenger_4.88x2.04" depart="0.0" departLane="0" departPos="6.50" departSpeed="8.43">
        <route edges="227"/>
        <param key="womd_track_index" value="7"/>
    </vehicle>
    <vehicle id="521" type="veh_passenger_5.38x2.10" depart="0.0" departLane="0" departPos="70.98" departSpeed="18.01">
        <route edges="218 184"/>
        <param key="womd_track_index" value="8"/>
    </vehicle>
    <vehicle id="534" type="veh_passenger_4.67x2.02" depart="0.0" departLane="0" departPos="52.04" departSpeed="0.00">
        <route edges="195"/>
        <param key="womd_track_index" value="9"/>
    </vehicle>
    <vehicle id="535" type="veh_passenger_4.36x1.86" depart="0.0" departLane="0" departPos="23.24" departSpeed="12.31">
        <route edges="198"/>
        <param key="womd_track_index" value="10"/>
    </vehicle>
    <vehicle id="602" type="veh_passenger_4.27x2.05" depart="0.0" departLane="0" departPos="64.88" departSpeed="0.00">
        <route edges="195"/>
        <param key="womd_track_index" value="11"/>
    </vehicle>
    <vehicle id="689" type="veh_passenger_5.29x1.80" depart="0.0" departLane="0" departPos="31.92" departSpeed="16.97">
        <route edges="182 206"/>
        <param key="womd_track_index" value="12"/>
    </vehicle>
    <vehicle id="733" type="veh_passenger_4.39x1.86" depart="0.0" departLane="0" departPos="61.18" departSpeed="22.35">
        <route edges="191 218 184"/>
        <param key="womd_track_index" value="13"/>
    </vehicle>
    <vehicle id="753" type="veh_passenger_8.05x2.34" depart="0.0" departLane="0" departPos="55.13" departSpeed="22.21">
        <route edges="194"/>
        <param key="womd_track_index" value="14"/>
    </vehicle>
    <vehicle id="777" type="veh_passenger_5.25x2.07" depart="0.0" departLane="0" departPos="40.41" departSpeed="7.09">
        <route edges="227 185"/>
        <param key="womd_track_index" value="15"/>
    </vehicle>
    <vehicle id="828" type="veh_passenger_5.30x1.93" depart="0.0" departLane="0" departPos="23.81" departSpeed="7.75">
        <route edges="227 185"/>
        <param key="womd_track_index" value="17"/>
    </vehicle>
    <vehicle id="845" type="veh_passenger_4.28x1.88" depart="0.0" departLane="0" departPos="25.77" departSpeed="0.00">
        <route edges="195"/>
        <param key="womd_track_index" value="19"/>
    </vehicle>
    <vehicle id="889" type="veh_passenger_5.20x2.04" depart="0.0" departLane="0" departPos="10.77" departSpeed="13.70">
        <route edges="196 224"/>
        <param key="womd_track_index" value="21"/>
    </vehicle>
    <vehicle id="945" type="veh_passenger_5.40x1.81" depart="0.0" departLane="0" departPos="28.97" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="23"/>
    </vehicle>
    <vehicle id="997" type="veh_passenger_4.48x2.03" depart="0.0" departLane="0" departPos="3.48" departSpeed="18.88">
        <route edges="203 194"/>
        <param key="womd_track_index" value="24"/>
    </vehicle>
    <vehicle id="999" type="veh_passenger_4.89x1.82" depart="0.0" departLane="0" departPos="33.93" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="25"/>
    </vehicle>
    <vehicle id="1008" type="veh_passenger_5.36x2.10" depart="0.0" departLane="0" departPos="13.30" departSpeed="0.00">
        <route edges="195"/>
        <param key="womd_track_index" value="26"/>
    </vehicle>
    <vehicle id="1019" type="veh_passenger_5.31x2.01" depart="0.0" departLane="0" departPos="70.02" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="27"/>
    </vehicle>
    <vehicle id="1187" type="veh_passenger_7.69x2.44" depart="0.0" departLane="0" departPos="4.78" departSpeed="15.34">
        <route edges="188"/>
        <param key="womd_track_index" value="29"/>
    </vehicle>
    <vehicle id="1258" type="veh_passenger_5.31x1.94" depart="0.0" departLane="0" departPos="8.43" departSpeed="12.92">
        <route edges="224 188"/>
        <param key="womd_track_index" value="30"/>
    </vehicle>
    <vehicle id="1425" type="veh_passenger_4.39x1.89" depart="0.0" departLane="0" departPos="31.53" departSpeed="21.37">
        <route edges="184"/>
        <param key="womd_track_index" value="32"/>
    </vehicle>
    <vehicle id="1468" type="veh_passenger_7.33x2.52" depart="0.0" departLane="0" departPos="89.98" departSpeed="12.59">
        <route edges="209 198"/>
        <param key="womd_track_index" value="34"/>
    </vehicle>
    <vehicle id="1514" type="veh_passenger_5.29x2.13" depart="0.0" departLane="0" departPos="3.02" departSpeed="12.60">
        <route edges="198"/>
        <param key="womd_track_index" value="35"/>
    </vehicle>
    <vehicle id="1563" type="veh_passenger_5.06x2.04" depart="0.0" departLane="0" departPos="19.66" departSpeed="0.00">
        <route edges="195"/>
        <param key="womd_track_index" value="37"/>
    </vehicle>
    <vehicle id="1627" type="veh_passenger_4.94x2.01" depart="0.0" departLane="0" departPos="4.22" departSpeed="21.07">
        <route edges="215 183"/>
        <param key="womd_track_index" value="39"/>
    </vehicle>
    <vehicle id="1652" type="veh_passenger_4.31x2.02" depart="0.0" departLane="0" departPos="53.08" departSpeed="10.27">
        <route edges="206 189"/>
        <param key="womd_track_index" value="40"/>
    </vehicle>
    <vehicle id="1653" type="veh_passenger_4.19x1.85" depart="0.0" departLane="0" departPos="57.58" departSpeed="5.60">
        <route edges="212"/>
        <param key="womd_track_index" value="41"/>
    </vehicle>
    <vehicle id="1659" type="veh_passenger_4.75x2.14" depart="0.0" departLane="0" departPos="39.73" departSpeed="19.10">
        <route edges="218 184"/>
        <param key="womd_track_index" value="42"/>
    </vehicle>
    <vehicle id="1661" type="veh_passenger_4.65x2.13" depart="0.0" departLane="0" departPos="30.01" departSpeed="6.45">
        <route edges="212 195"/>
        <param key="womd_track_index" value="43"/>
    </vehicle>
    <vehicle id="1724" type="veh_passenger_4.77x2.06" depart="0.0" departLane="0" departPos="63.74" departSpeed="12.12">
        <route edges="198"/>
        <param key="womd_track_index" value="44"/>
    </vehicle>
    <vehicle id="1746" type="veh_passenger_5.24x2.05" depart="0.0" departLane="0" departPos="33.24" departSpeed="11.41">
        <route edges="224 188"/>
        <param key="womd_track_index" value="45"/>
    </vehicle>
    <vehicle id="1848" type="veh_passenger_4.87x2.02" depart="0.0" departLane="0" departPos="11.61" departSpeed="6.27">
        <route edges="185"/>
        <param key="womd_track_index" value="47"/>
    </vehicle>
    <vehicle id="1882" type="veh_passenger_4.65x2.03" depart="0.0" departLane="0" departPos="47.82" departSpeed="15.65">
        <route edges="186 209"/>
        <param key="womd_track_index" value="49"/>
    </vehicle>
    <vehicle id="1913" type="veh_passenger_4.19x1.85" depart="0.0" departLane="0" departPos="51.80" departSpeed="14.30">
        <route edges="196 224"/>
        <param key="womd_track_index" value="50"/>
    </vehicle>
    <vehicle id="2102" type="veh_passenger_4.33x1.97" depart="0.0" departLane="0" departPos="36.53" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="55"/>
    </vehicle>
    <vehicle id="2237" type="veh_passenger_5.29x1.98" depart="0.0" departLane="0" departPos="72.92" departSpeed="11.18">
        <route edges="221 199"/>
        <param key="womd_track_index" value="58"/>
    </vehicle>
    <vehicle id="2263" type="cyc_bicycle_1.77x0.61" depart="0.0" departLane="0" departPos="35.96" departSpeed="6.28">
        <route edges="185"/>
        <param key="womd_track_index" value="59"/>
    </vehicle>
    <vehicle id="2275" type="veh_passenger_4.10x2.07" depart="0.0" departLane="0" departPos="38.95" departSpeed="22.35">
        <route edges="193"/>
        <param key="womd_track_index" value="60"/>
    </vehicle>
    <vehicle id="2278" type="veh_passenger_5.33x2.07" depart="0.0" departLane="0" departPos="26.30" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="61"/>
    </vehicle>
    <vehicle id="2413" type="veh_passenger_4.13x1.87" depart="0.0" departLane="0" departPos="7.51" departSpeed="19.41">
        <route edges="183"/>
        <param key="womd_track_index" value="64"/>
    </vehicle>
    <vehicle id="2447" type="veh_passenger_4.29x1.88" depart="0.0" departLane="0" departPos="65.62" departSpeed="13.09">
        <route edges="209 198"/>
        <param key="womd_track_index" value="65"/>
    </vehicle>
    <vehicle id="2464" type="veh_passenger_4.57x2.11" depart="0.0" departLane="0" departPos="58.61" departSpeed="14.35">
        <route edges="189"/>
        <param key="womd_track_index" value="66"/>
    </vehicle>
    <vehicle id="2518" type="veh_passenger_4.86x1.95" depart="0.0" departLane="0" departPos="25.34" departSpeed="6.28">
        <route edges="185"/>
        <param key="womd_track_index" value="67"/>
    </vehicle>
    <vehicle id="2564" type="veh_passenger_4.55x1.97" depart="0.0" departLane="0" departPos="8.14" departSpeed="12.88">
        <route edges="189"/>
        <param key="womd_track_index" value="70"/>
    </vehicle>
    <vehicle id="2571" type="veh_passenger_5.35x1.83" depart="0.0" departLane="0" departPos="44.00" departSpeed="12.11">
        <route edges="198"/>
        <param key="womd_track_index" value="71"/>
    </vehicle>
    <vehicle id="2575" type="veh_passenger_4.67x2.02" depart="0.0" departLane="0" departPos="64.81" departSpeed="20.19">
        <route edges="215 183"/>
        <param key="womd_track_index" value="72"/>
    </vehicle>
    <vehicle id="2580" type="veh_passenger_4.33x2.07" depart="0.0" departLane="0" departPos="23.45" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="73"/>
    </vehicle>
    <vehicle id="2718" type="veh_passenger_4.29x1.90" depart="0.0" departLane="0" departPos="35.58" departSpeed="22.03">
        <route edges="181 203 194"/>
        <param key="womd_track_index" value="74"/>
    </vehicle>
    <vehicle id="2859" type="veh_passenger_5.36x1.80" depart="0.0" departLane="0" departPos="44.63" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="75"/>
    </vehicle>
    <vehicle id="2925" type="veh_passenger_4.36x1.98" depart="0.0" departLane="0" departPos="59.96" departSpeed="22.23">
        <route edges="180 200 193"/>
        <param key="womd_track_index" value="78"/>
    </vehicle>
    <vehicle id="2949" type="veh_passenger_4.29x2.04" depart="0.0" departLane="0" departPos="100.10" departSpeed="21.20">
        <route edges="203 194"/>
        <param key="womd_track_index" value="79"/>
    </vehicle>
    <vehicle id="2993" type="veh_passenger_4.26x1.97" depart="0.0" departLane="0" departPos="29.07" departSpeed="12.67">
        <route edges="197 227"/>
        <param key="womd_track_index" value="80"/>
    </vehicle>
    <vehicle id="3025" type="veh_passenger_4.48x1.93" depart="0.0" departLane="0" departPos="26.61" departSpeed="15.23">
        <route edges="196 224"/>
        <param key="womd_track_index" value="82"/>
    </vehicle>
    <vehicle id="3107" type="veh_passenger_5.36x2.00" depart="0.0" departLane="0" departPos="50.83" departSpeed="19.31">
        <route edges="192 221"/>
        <param key="womd_track_index" value="83"/>
    </vehicle>
    <vehicle id="3129" type="veh_passenger_4.81x1.96" depart="0.0" departLane="0" departPos="28.82" departSpeed="9.04">
        <route edges="206 189"/>
        <param key="womd_track_index" value="84"/>
    </vehicle>
    <vehicle id="3140" type="veh_passenger_5.22x2.06" depart="0.0" departLane="0" departPos="56.06" departSpeed="6.51">
        <route edges="227 185"/>
        <param key="womd_track_index" value="85"/>
    </vehicle>
    <vehicle id="3146" type="veh_passenger_4.73x1.87" depart="0.0" departLane="0" departPos="10.46" departSpeed="22.35">
        <route edges="193"/>
        <param key="womd_track_index" value="86"/>
    </vehicle>
    <vehicle id="3179" type="veh_passenger_4.29x2.06" depart="0.0" departLane="0" departPos="11.50" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="87"/>
    </vehicle>
    <vehicle id="3348" type="veh_passenger_4.43x2.02" depart="0.0" departLane="0" departPos="17.99" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="89"/>
    </vehicle>
    <vehicle id="3442" type="veh_passenger_4.63x2.10" depart="0.0" departLane="0" departPos="70.72" departSpeed="0.00">
        <route edges="195"/>
        <param key="womd_track_index" value="92"/>
    </vehicle>
    <vehicle id="3662" type="veh_passenger_4.55x2.14" depart="0.0" departLane="0" departPos="73.82" departSpeed="10.58">
        <route edges="182 206 189"/>
        <param key="womd_track_index" value="95"/>
    </vehicle>
    <vehicle id="3742" type="veh_passenger_4.22x1.94" depart="0.0" departLane="0" departPos="72.67" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="97"/>
    </vehicle>
    <vehicle id="3780" type="veh_passenger_5.12x1.97" depart="0.0" departLane="0" departPos="43.43" departSpeed="10.15">
        <route edges="221 199"/>
        <param key="womd_track_index" value="98"/>
    </vehicle>
    <vehicle id="3814" type="veh_passenger_6.38x2.40" depart="0.0" departLane="0" departPos="62.20" departSpeed="22.35">
        <route edges="184"/>
        <param key="womd_track_index" value="100"/>
    </vehicle>
    <vehicle id="3834" type="veh_passenger_4.30x1.80" depart="0.0" departLane="0" departPos="45.92" departSpeed="0.00">
        <route edges="195"/>
        <param key="womd_track_index" value="102"/>
    </vehicle>
    <vehicle id="3875" type="veh_passenger_5.02x2.13" depart="0.0" departLane="0" departPos="52.93" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="106"/>
    </vehicle>
    <vehicle id="3971" type="veh_passenger_4.76x2.07" depart="0.0" departLane="0" departPos="61.33" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="109"/>
    </vehicle>
    <vehicle id="4000" type="veh_passenger_5.33x2.00" depart="0.0" departLane="0" departPos="39.30" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="111"/>
    </vehicle>
    <vehicle id="4050" type="veh_passenger_4.19x1.92" depart="0.0" departLane="0" departPos="84.78" departSpeed="15.62">
        <route edges="224 188"/>
        <param key="womd_track_index" value="112"/>
    </vehicle>
    <vehicle id="4093" type="veh_passenger_4.80x1.84" depart="0.0" departLane="0" departPos="32.27" departSpeed="0.00">
        <route edges="195"/>
        <param key="womd_track_index" value="113"/>
    </vehicle>
    <vehicle id="4113" type="veh_passenger_4.30x2.09" depart="0.0" departLane="0" departPos="16.53" departSpeed="20.20">
        <route edges="181 203 194"/>
        <param key="womd_track_index" value="114"/>
    </vehicle>
    <vehicle id="4130" type="veh_passenger_4.21x2.08" depart="0.0" departLane="0" departPos="36.91" departSpeed="16.93">
        <route edges="192 221"/>
        <param key="womd_track_index" value="115"/>
    </vehicle>
    <vehicle id="4189" type="veh_passenger_4.31x1.91" depart="0.0" departLane="0" departPos="69.75" departSpeed="6.35">
        <route edges="227 185"/>
        <param key="womd_track_index" value="116"/>
    </vehicle>
    <vehicle id="4199" type="veh_passenger_4.37x1.81" depart="0.0" departLane="0" departPos="58.72" departSpeed="0.00">
        <route edges="195"/>
        <param key="womd_track_index" value="117"/>
    </vehicle>
    <vehicle id="4215" type="veh_passenger_4.26x1.88" depart="0.0" departLane="0" departPos="31.44" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="118"/>
    </vehicle>
    <vehicle id="4327" type="veh_passenger_5.40x1.90" depart="0.0" departLane="0" departPos="18.25" departSpeed="21.22">
        <route edges="191 218 184"/>
        <param key="womd_track_index" value="119"/>
    </vehicle>
    <vehicle id="4392" type="veh_passenger_5.35x1.94" depart="0.0" departLane="0" departPos="47.23" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="120"/>
    </vehicle>
    <vehicle id="4533" type="veh_passenger_5.32x1.90" depart="0.0" departLane="0" departPos="42.03" departSpeed="0.00">
        <route edges="185"/>
        <param key="womd_track_index" value="121"/>
    </vehicle>
    <vehicle id="4538" type="cyc_bicycle_1.74x0.75" depart="0.0" departLane="0" departPos="67.52" departSpeed="5.55">
        <route edges="212 195"/>
        <param key="womd_track_index" value="122"/>
    </vehicle>
    <vehicle id="4665" type="veh_passenger_4.66x1.83" depart="0.0" departLane="0" departPos="34.40" departSpeed="20.76">
        <route edges="215 183"/>
        <param key="womd_track_index" value="123"/>
    </vehicle>
    <vehicle id="4710" type="veh_passenger_4.87x1.82" depart="0.0" departLane="0" departPos="44.64" departSpeed="5.92">
        <route edges="212 195"/>
        <param key="womd_track_index" value="126"/>
    </vehicle>
    <vehicle id="4715" type="veh_passenger_4.81x2.09" depart="0.0" departLane="0" departPos="4.91" departSpeed="15.65">
        <route edges="186 209"/>
        <param key="womd_track_index" value="127"/>
    </vehicle>
    <vehicle id="4743" type="cyc_bicycle_1.72x0.83" depart="0.0" departLane="0" departPos="48.21" departSpeed="5.12">
        <route edges="187 212"/>
        <param key="womd_track_index" value="128"/>
    </vehicle>
    <vehicle id="4887" type="veh_passenger_5.00x2.12" depart="0.0" departLane="0" departPos="56.09" departSpeed="9.73">
        <route edges="197 227"/>
        <param key="womd_track_index" value="130"/>
    </vehicle>
    <vehicle id="3819" type="veh_passenger_4.19x1.85" depart="0.9" departLane="0" departPos="62.55" departSpeed="5.54">
        <route edges="212 195"/>
        <param key="womd_track_index" value="101"/>
    </vehicle>
    <vehicle id="101" type="veh_passenger_4.35x1.82" depart="1.0" departLane="0" departPos="4.45" departSpeed="15.65">
        <route edges="197 227"/>
        <param key="womd_track_index" value="1"/>
    </vehicle>
    <vehicle id="3255" type="veh_passenger_9.32x2.39" depart="1.1" departLane="0" departPos="9.42" departSpeed="15.65">
        <route edges="187 212"/>
        <param key="womd_track_index" value="88"/>
    </vehicle>
    <vehicle id="3995" type="veh_passenger_4.20x1.86" depart="1.3" departLane="0" departPos="4.30" departSpeed="22.02">
        <route edges="181 203"/>
        <param key="womd_track_index" value="110"/>
    </vehicle>
    <vehicle id="4805" type="veh_passenger_5.14x2.02" depart="1.4" departLane="0" departPos="5.24" departSpeed="22.35">
        <route edges="180 200 193"/>
        <param key="womd_track_index" value="129"/>
    </vehicle>
    <vehicle id="1526" type="veh_passenger_4.69x1.82" depart="1.7" departLane="0" departPos="4.79" departSpeed="22.35">
        <route edges="191 218"/>
        <param key="womd_track_index" value="36"/>
    </vehicle>
    <vehicle id="2554" type="veh_passenger_4.36x2.11" depart="2.0" departLane="0" departPos="4.46" departSpeed="15.65">
        <route edges="186 209"/>
        <param key="womd_track_index" value="69"/>
    </vehicle>
    <vehicle id="2078" type="veh_passenger_4.27x2.14" depart="2.7" departLane="0" departPos="4.37" departSpeed="14.62">
        <route edges="197 227"/>
        <param key="womd_track_index" value="54"/>
    </vehicle>
    <vehicle id="2341" type="veh_passenger_4.17x1.95" depart="2.8" departLane="0" departPos="4.27" departSpeed="15.65">
        <route edges="196 224"/>
        <param key="womd_track_index" value="62"/>
    </vehicle>
    <vehicle id="874" type="veh_passenger_4.16x2.11" depart="3.0" departLane="0" departPos="4.25" departSpeed="22.35">
        <route edges="181 203"/>
        <param key="womd_track_index" value="20"/>
    </vehicle>
    <vehicle id="2344" type="veh_passenger_8.11x2.51" depart="3.1" departLane="0" departPos="8.21" departSpeed="21.42">
        <route edges="192 221"/>
        <param key="womd_track_index" value="63"/>
    </vehicle>
    <vehicle id="3868" type="veh_passenger_5.16x1.81" depart="3.4" departLane="0" departPos="5.25" departSpeed="22.27">
        <route edges="182 206"/>
        <param key="womd_track_index" value="105"/>
    </vehicle>
    <vehicle id="4699" type="veh_passenger_4.91x2.06" depart="3.4" departLane="0" departPos="5.00" departSpeed="22.17">
        <route edges="180 200"/>
        <param key="womd_track_index" value="124"/>
    </vehicle>
    <vehicle id="1318" type="veh_passenger_5.24x2.14" depart="3.6" departLane="0" departPos="5.34" departSpeed="15.65">
        <route edges="186"/>
        <param key="womd_track_index" value="31"/>
    </vehicle>
    <vehicle id="3484" type="veh_passenger_4.72x2.00" depart="3.6" departLane="0" departPos="4.82" departSpeed="21.04">
        <route edges="190 215"/>
        <param key="womd_track_index" value="93"/>
    </vehicle>
    <vehicle id="840" type="veh_passenger_5.25x2.12" depart="3.9" departLane="0" departPos="5.35" departSpeed="22.35">
        <route edges="191 218"/>
        <param key="womd_track_index" value="18"/>
    </vehicle>
    <vehicle id="3791" type="veh_passenger_4.30x1.84" depart="3.9" departLane="0" departPos="4.40" departSpeed="15.17">
        <route edges="196 224"/>
        <param key="womd_track_index" value="99"/>
    </vehicle>
    <vehicle id="3405" type="veh_passenger_4.53x1.98" depart="4.0" departLane="0" departPos="4.63" departSpeed="15.32">
        <route edges="187"/>
        <param key="womd_track_index" value="90"/>
    </vehicle>
    <vehicle id="1579" type="veh_passenger_4.43x1.83" depart="4.2" departLane="0" departPos="4.52" departSpeed="18.38">
        <route edges="181 203"/>
        <param key="womd_track_index" value="38"/>
    </vehicle>
    <vehicle id="3720" type="veh_passenger_4.35x2.05" depart="4.8" departLane="0" departPos="4.45" departSpeed="20.18">
        <route edges="192"/>
        <param key="womd_track_index" value="96"/>
    </vehicle>
    <vehicle id="245" type="veh_passenger_5.24x2.14" depart="4.9" departLane="0" departPos="27.95" departSpeed="15.65">
        <route edges="186 209"/>
        <param key="womd_track_index" value="2"/>
    </vehicle>
    <vehicle id="1449" type="veh_passenger_5.38x2.10" depart="4.9" departLane="0" departPos="59.15" departSpeed="18.06">
        <route edges="184"/>
        <param key="womd_track_index" value="33"/>
    </vehicle>
    <vehicle id="2861" type="cyc_bicycle_1.65x0.73" depart="5.0" departLane="0" departPos="1.75" departSpeed="5.36">
        <route edges="192"/>
        <param key="womd_track_index" value="76"/>
    </vehicle>
    <vehicle id="2212" type="veh_passenger_4.58x2.07" depart="5.2" departLane="0" departPos="4.67" departSpeed="22.17">
        <route edges="191 218"/>
        <param key="womd_track_index" value="56"/>
    </vehicle>
    <vehicle id="3934" type="veh_passenger_4.96x2.15" depart="5.4" departLane="0" departPos="5.05" departSpeed="20.66">
        <route edges="180 200"/>
        <param key="womd_track_index" value="108"/>
    </vehicle>
    <vehicle id="1948" type="veh_passenger_4.55x1.88" depart="5.7" departLane="0" departPos="4.65" departSpeed="22.35">
        <route edges="190 215"/>
        <param key="womd_track_index" value="51"/>
    </vehicle>
    <vehicle id="2526" type="veh_passenger_4.90x1.98" depart="5.7" departLane="0" departPos="5.00" departSpeed="15.65">
        <route edges="196"/>
        <param key="womd_track_index" value="68"/>
    </vehicle>
    <vehicle id="783" type="veh_passenger_4.74x2.14" depart="6.2" departLane="0" departPos="4.84" departSpeed="15.65">
        <route edges="197"/>
        <param key="womd_track_index" value="16"/>
    </vehicle>
    <vehicle id="3857" type="veh_passenger_9.15x2.58" depart="6.2" departLane="0" departPos="9.25" departSpeed="15.65">
        <route edges="186"/>
        <param key="womd_track_index" value="104"/>
    </vehicle>
    <vehicle id="2886" type="veh_passenger_5.20x1.86" depart="6.7" departLane="0" departPos="5.30" departSpeed="21.70">
        <route edges="181"/>
        <param key="womd_track_index" value="77"/>
    </vehicle>
    <vehicle id="4701" type="veh_passenger_4.61x1.96" depart="6.7" departLane="0" departPos="4.71" departSpeed="12.83">
        <route edges="197"/>
        <param key="womd_track_index" value="125"/>
    </vehicle>
    <vehicle id="1806" type="veh_passenger_4.20x2.09" depart="6.8" departLane="0" departPos="4.29" departSpeed="21.18">
        <route edges="190"/>
        <param key="womd_track_index" value="46"/>
    </vehicle>
    <vehicle id="3931" type="veh_passenger_4.16x1.94" depart="7.2" departLane="0" departPos="4.26" departSpeed="15.65">
        <route edges="196"/>
        <param key="womd_track_index" value="107"/>
    </vehicle>
    <vehicle id="917" type="veh_passenger_4.88x1.86" depart="7.3" departLane="0" departPos="4.98" departSpeed="20.04">
        <route edges="191"/>
        <param key="womd_track_index" value="22"/>
    </vehicle>
    <vehicle id="3598" type="veh_passenger_5.36x2.00" depart="7.6" departLane="0" departPos="76.14" departSpeed="11.18">
        <route edges="221 199"/>
        <param key="womd_track_index" value="94"/>
    </vehicle>
    <vehicle id="1105" type="veh_passenger_4.95x1.80" depart="7.7" departLane="0" departPos="5.05" departSpeed="15.65">
        <route edges="187"/>
        <param key="womd_track_index" value="28"/>
    </vehicle>
    <vehicle id="2065" type="veh_passenger_4.65x2.03" depart="7.7" departLane="0" departPos="107.35" departSpeed="15.65">
        <route edges="209 198"/>
        <param key="womd_track_index" value="53"/>
    </vehicle>
    <vehicle id="2048" type="veh_passenger_4.51x1.89" depart="7.9" departLane="0" departPos="4.60" departSpeed="22.35">
        <route edges="182"/>
        <param key="womd_track_index" value="52"/>
    </vehicle>
    <vehicle id="1867" type="veh_passenger_4.54x2.12" depart="8.4" departLane="0" departPos="4.63" departSpeed="22.29">
        <route edges="181"/>
        <param key="womd_track_index" value="48"/>
    </vehicle>
    <vehicle id="3441" type="veh_passenger_4.37x2.13" depart="8.5" departLane="0" departPos="4.47" departSpeed="14.71">
        <route edges="196"/>
        <param key="womd_track_index" value="91"/>
    </vehicle>
    <vehicle id="3838" type="veh_passenger_4.87x1.93" depart="8.7" departLane="0" departPos="4.96" departSpeed="22.35">
        <route edges="180"/>
        <param key="womd_track_index" value="103"/>
    </vehicle>
    <vehicle id="3003" type="veh_passenger_5.37x1.94" depart="8.8" departLane="0" departPos="5.47" departSpeed="20.06">
        <route edges="182"/>
        <param key="womd_track_index" value="81"/>
    </vehicle>
    <vehicle id="2220" type="cyc_bicycle_1.68x0.63" depart="9.0" departLane="0" departPos="0.94" departSpeed="6.13">
        <route edges="182"/>
        <param key="womd_track_index" value="57"/>
    </vehicle>
</routes>
