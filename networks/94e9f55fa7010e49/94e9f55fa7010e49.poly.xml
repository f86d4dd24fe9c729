<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="crosswalk_107" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="1702.467,-8956.866 1713.037,-8966.252 1710.381,-8969.243 1699.811,-8959.856 1702.467,-8956.866"/>
    <poly id="crosswalk_108" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="1722.1,-8965.898 1730.041,-8954.203 1733.35,-8956.45 1725.41,-8968.145 1722.1,-8965.898"/>
    <poly id="crosswalk_109" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="1730.422,-8947.964 1720.452,-8937.942 1723.288,-8935.121 1733.257,-8945.143 1730.422,-8947.964"/>
    <poly id="crosswalk_110" type="crosswalk" color="255,255,255" fill="1" layer="1" shape="1709.74,-8938.833 1700.663,-8949.671 1697.597,-8947.102 1706.673,-8936.265 1709.74,-8938.833"/>
</additional>
