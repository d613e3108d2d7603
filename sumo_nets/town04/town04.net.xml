<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="80.00,80.00,760.00,520.00" origBoundary="80.00,80.00,760.00,520.00" projParameter="!"/>

    <edge id=":g00_0" function="internal">
        <lane id=":g00_0_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="14.62" width="3.20" shape="598.40,227.20 597.94,222.74 596.65,219.54 594.71,217.00 592.25,214.52"/>
    </edge>
    <edge id=":g00_1" function="internal">
        <lane id=":g00_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="598.40,227.20 598.95,223.35 600.60,220.60 603.35,218.95 607.20,218.40"/>
    </edge>
    <edge id=":g00_2" function="internal">
        <lane id=":g00_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="607.20,221.60 604.75,221.95 603.00,223.00 602.88,223.20"/>
    </edge>
    <edge id=":g00_3" function="internal">
        <lane id=":g00_3_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="2.76" width="3.20" shape="607.20,221.60 604.46,221.29"/>
    </edge>
    <edge id=":g00_4" function="internal">
        <lane id=":g00_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="602.88,223.20 601.95,224.75 601.60,227.20"/>
    </edge>
    <edge id=":g00_5" function="internal">
        <lane id=":g00_5_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="14.20" width="3.20" shape="604.46,221.29 603.32,221.16 599.53,219.83 595.84,217.62 592.25,214.52"/>
    </edge>
    <edge id=":g00_c0" function="crossing" crossingEdges="g00_g01 g01_g00">
        <lane id=":g00_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="603.20,225.20 596.80,225.20" outlineShape="603.20,227.20 596.80,227.20 596.70,224.43 596.48,223.20 607.20,223.20 605.98,223.31 604.98,223.64 604.20,224.20 603.64,224.98 603.31,225.98"/>
    </edge>
    <edge id=":g00_c1" function="crossing" crossingEdges="g00_g10 g10_g00">
        <lane id=":g00_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="605.20,216.80 605.20,223.20" outlineShape="607.20,216.70 607.20,223.30 603.20,227.20 605.20,227.20 607.20,225.20 607.20,223.20 603.20,227.20 603.20,216.63 603.93,216.71"/>
    </edge>
    <edge id=":g00_w0" function="walkingarea">
        <lane id=":g00_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="594.80,227.20 596.80,227.20 596.70,224.43 596.34,222.36 595.67,220.72 594.62,219.24 593.12,217.64"/>
    </edge>
    <edge id=":g00_w1" function="walkingarea">
        <lane id=":g00_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="603.20,227.20 605.20,227.20 607.20,225.20 607.20,223.20 605.98,223.31 604.98,223.64 604.20,224.20 603.64,224.98 603.31,225.98"/>
    </edge>
    <edge id=":g00_w2" function="walkingarea">
        <lane id=":g00_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="607.20,216.80 607.20,214.80 594.72,214.43 596.44,215.28 598.55,215.95 601.04,216.42 603.93,216.71"/>
    </edge>
    <edge id=":g01_0" function="internal">
        <lane id=":g01_0_0" index="0" disallow="pedestrian bicycle" speed="6.21" length="8.76" width="3.20" shape="598.40,307.20 598.04,304.86 596.97,303.27 595.18,302.43 592.68,302.34"/>
    </edge>
    <edge id=":g01_1" function="internal">
        <lane id=":g01_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="598.40,307.20 598.40,292.80"/>
    </edge>
    <edge id=":g01_2" function="internal">
        <lane id=":g01_2_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="598.40,307.20 598.95,303.35 600.60,300.60 603.35,298.95 607.20,298.40"/>
    </edge>
    <edge id=":g01_3" function="internal">
        <lane id=":g01_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="607.20,301.60 604.75,301.95 603.00,303.00 602.88,303.20"/>
    </edge>
    <edge id=":g01_4" function="internal">
        <lane id=":g01_4_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="14.55" width="3.20" shape="607.20,301.60 602.56,301.65 599.08,301.78 596.03,302.01 592.68,302.34"/>
    </edge>
    <edge id=":g01_5" function="internal">
        <lane id=":g01_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.15" width="3.20" shape="607.20,301.60 603.35,301.05 603.13,300.92"/>
    </edge>
    <edge id=":g01_12" function="internal">
        <lane id=":g01_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="602.88,303.20 601.95,304.75 601.60,307.20"/>
    </edge>
    <edge id=":g01_13" function="internal">
        <lane id=":g01_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.04" width="3.20" shape="603.13,300.92 600.60,299.40 598.95,296.65 598.40,292.80"/>
    </edge>
    <edge id=":g01_6" function="internal">
        <lane id=":g01_6_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="601.60,292.80 601.95,295.25 603.00,297.00 604.75,298.05 607.20,298.40"/>
    </edge>
    <edge id=":g01_7" function="internal">
        <lane id=":g01_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="601.60,292.80 601.60,307.20"/>
    </edge>
    <edge id=":g01_8" function="internal">
        <lane id=":g01_8_0" index="0" disallow="pedestrian bicycle" speed="8.41" length="14.59" width="3.20" shape="601.60,292.80 601.04,296.64 599.37,299.51 596.58,301.41 592.68,302.34"/>
    </edge>
    <edge id=":g01_9" function="internal">
        <lane id=":g01_9_0" index="0" disallow="pedestrian bicycle" speed="6.31" length="4.55" width="3.20" shape="592.30,297.62 594.97,297.55 596.69,296.80"/>
    </edge>
    <edge id=":g01_10" function="internal">
        <lane id=":g01_10_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="14.93" width="3.20" shape="592.30,297.62 595.68,297.95 598.82,298.20 602.42,298.35 607.20,298.40"/>
    </edge>
    <edge id=":g01_11" function="internal">
        <lane id=":g01_11_0" index="0" disallow="pedestrian bicycle" speed="8.50" length="5.65" width="3.20" shape="592.30,297.62 596.37,298.57 597.60,299.38"/>
    </edge>
    <edge id=":g01_14" function="internal">
        <lane id=":g01_14_0" index="0" disallow="pedestrian bicycle" speed="6.31" length="4.52" width="3.20" shape="596.69,296.80 596.87,296.72 598.02,295.14 598.40,292.80"/>
    </edge>
    <edge id=":g01_15" function="internal">
        <lane id=":g01_15_0" index="0" disallow="pedestrian bicycle" speed="8.50" length="9.25" width="3.20" shape="597.60,299.38 599.27,300.48 601.02,303.36 601.60,307.20"/>
    </edge>
    <edge id=":g01_c0" function="crossing" crossingEdges="g01_g02 g02_g01">
        <lane id=":g01_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="603.20,305.20 596.80,305.20" outlineShape="603.20,307.20 596.80,307.20 596.69,306.09 596.36,305.21 595.81,304.55 595.04,304.12 594.63,304.03 596.80,303.20 603.20,303.20 605.31,303.53 604.98,303.64 604.20,304.20 603.64,304.98 603.31,305.98"/>
    </edge>
    <edge id=":g01_c1" function="crossing" crossingEdges="g01_g11 g11_g01">
        <lane id=":g01_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="605.20,296.80 605.20,303.20" outlineShape="607.20,296.80 607.20,303.20 603.20,307.20 605.20,307.20 607.20,305.20 607.20,303.20 603.20,307.20 603.20,292.80 603.31,294.02 603.64,295.02 604.20,295.80 604.98,296.36 605.98,296.69"/>
    </edge>
    <edge id=":g01_c2" function="crossing" crossingEdges="g01_g00 g00_g01">
        <lane id=":g01_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="596.80,294.80 603.20,294.80" outlineShape="596.80,292.80 603.20,292.80 603.31,294.02 603.64,295.02 604.20,295.80 604.98,296.36 605.31,296.47 603.20,296.80 596.80,296.80 594.64,295.91 594.87,295.86 595.71,295.44 596.32,294.79 596.68,293.91"/>
    </edge>
    <edge id=":g01_w0" function="walkingarea">
        <lane id=":g01_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="594.80,307.20 596.80,307.20 596.69,306.09 596.36,305.21 595.81,304.55 595.04,304.12 594.05,303.91"/>
    </edge>
    <edge id=":g01_w1" function="walkingarea">
        <lane id=":g01_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="603.20,307.20 605.20,307.20 607.20,305.20 607.20,303.20 605.98,303.31 604.98,303.64 604.20,304.20 603.64,304.98 603.31,305.98"/>
    </edge>
    <edge id=":g01_w2" function="walkingarea">
        <lane id=":g01_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="607.20,296.80 607.20,294.80 605.20,292.80 603.20,292.80 603.31,294.02 603.64,295.02 604.20,295.80 604.98,296.36 605.98,296.69"/>
    </edge>
    <edge id=":g01_w3" function="walkingarea">
        <lane id=":g01_w3_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="596.80,292.80 594.80,292.80 593.78,296.06 594.87,295.86 595.71,295.44 596.32,294.79 596.68,293.91"/>
    </edge>
    <edge id=":g02_0" function="internal">
        <lane id=":g02_0_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="607.20,381.60 603.35,381.05 600.60,379.40 598.95,376.65 598.40,372.80"/>
    </edge>
    <edge id=":g02_1" function="internal">
        <lane id=":g02_1_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="601.60,372.80 601.95,375.25 603.00,377.00 604.75,378.05 607.20,378.40"/>
    </edge>
    <edge id=":g02_2" function="internal">
        <lane id=":g02_2_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="10.38" width="3.20" shape="592.25,385.48 594.94,382.39 596.86,379.24 597.74,376.80"/>
    </edge>
    <edge id=":g02_3" function="internal">
        <lane id=":g02_3_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="16.96" width="3.20" shape="592.25,385.48 595.84,382.38 599.53,380.17 603.32,378.84 607.20,378.40"/>
    </edge>
    <edge id=":g02_4" function="internal">
        <lane id=":g02_4_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="4.07" width="3.20" shape="597.74,376.80 598.02,376.04 598.40,372.80"/>
    </edge>
    <edge id=":g02_c0" function="crossing" crossingEdges="g02_g12 g12_g02">
        <lane id=":g02_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="605.20,376.80 605.20,383.20" outlineShape="607.20,376.80 607.20,383.20 603.93,383.29 603.20,383.37 603.20,372.80 603.31,374.02 603.64,375.02 604.20,375.80 604.98,376.36 605.98,376.69"/>
    </edge>
    <edge id=":g02_c1" function="crossing" crossingEdges="g02_g01 g01_g02">
        <lane id=":g02_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="596.80,374.80 603.20,374.80" outlineShape="596.80,372.80 603.20,372.80 607.20,376.80 607.20,374.80 605.20,372.80 603.20,372.80 607.20,376.80 596.13,376.80 596.17,376.69 596.64,374.75"/>
    </edge>
    <edge id=":g02_w0" function="walkingarea">
        <lane id=":g02_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="607.20,385.20 607.20,383.20 603.93,383.29 601.04,383.58 598.55,384.05 596.44,384.72 594.72,385.57"/>
    </edge>
    <edge id=":g02_w1" function="walkingarea">
        <lane id=":g02_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="607.20,376.80 607.20,374.80 605.20,372.80 603.20,372.80 603.31,374.02 603.64,375.02 604.20,375.80 604.98,376.36 605.98,376.69"/>
    </edge>
    <edge id=":g02_w2" function="walkingarea">
        <lane id=":g02_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="596.80,372.80 594.80,372.80 592.86,382.45 594.28,380.54 595.38,378.63 596.17,376.69 596.64,374.75"/>
    </edge>
    <edge id=":g10_0" function="internal">
        <lane id=":g10_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="678.40,227.20 678.05,224.75 677.00,223.00 675.25,221.95 672.80,221.60"/>
    </edge>
    <edge id=":g10_1" function="internal">
        <lane id=":g10_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="678.40,227.20 678.95,223.35 680.60,220.60 683.35,218.95 687.20,218.40"/>
    </edge>
    <edge id=":g10_2" function="internal">
        <lane id=":g10_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="687.20,221.60 684.75,221.95 683.00,223.00 682.88,223.20"/>
    </edge>
    <edge id=":g10_3" function="internal">
        <lane id=":g10_3_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="687.20,221.60 672.80,221.60"/>
    </edge>
    <edge id=":g10_6" function="internal">
        <lane id=":g10_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="682.88,223.20 681.95,224.75 681.60,227.20"/>
    </edge>
    <edge id=":g10_4" function="internal">
        <lane id=":g10_4_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="672.80,218.40 687.20,218.40"/>
    </edge>
    <edge id=":g10_5" function="internal">
        <lane id=":g10_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="672.80,218.40 676.65,218.95 676.80,219.04"/>
    </edge>
    <edge id=":g10_7" function="internal">
        <lane id=":g10_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="676.80,219.04 679.40,220.60 681.05,223.35 681.60,227.20"/>
    </edge>
    <edge id=":g10_c0" function="crossing" crossingEdges="g10_g11 g11_g10">
        <lane id=":g10_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="683.20,225.20 676.80,225.20" outlineShape="683.20,227.20 676.80,227.20 672.80,223.20 672.80,225.20 674.80,227.20 676.80,227.20 672.80,223.20 687.20,223.20 685.98,223.31 684.98,223.64 684.20,224.20 683.64,224.98 683.31,225.98"/>
    </edge>
    <edge id=":g10_c1" function="crossing" crossingEdges="g10_g20 g20_g10">
        <lane id=":g10_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="685.20,216.80 685.20,223.20" outlineShape="687.20,216.70 687.20,223.30 683.20,227.20 685.20,227.20 687.20,225.20 687.20,223.20 683.20,227.20 683.20,216.80"/>
    </edge>
    <edge id=":g10_c2" function="crossing" crossingEdges="g10_g00 g00_g10">
        <lane id=":g10_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="674.80,223.20 674.80,216.80" outlineShape="672.80,223.30 672.80,216.70 676.80,216.80 676.80,227.20 676.69,225.98 676.36,224.98 675.80,224.20 675.02,223.64 674.02,223.31"/>
    </edge>
    <edge id=":g10_w0" function="walkingarea">
        <lane id=":g10_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="672.80,223.20 672.80,225.20 674.80,227.20 676.80,227.20 676.69,225.98 676.36,224.98 675.80,224.20 675.02,223.64 674.02,223.31"/>
    </edge>
    <edge id=":g10_w1" function="walkingarea">
        <lane id=":g10_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="683.20,227.20 685.20,227.20 687.20,225.20 687.20,223.20 685.98,223.31 684.98,223.64 684.20,224.20 683.64,224.98 683.31,225.98"/>
    </edge>
    <edge id=":g10_w2" function="walkingarea">
        <lane id=":g10_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="683.20,216.80 687.20,216.80 687.20,214.80 672.80,214.80 672.80,216.80 676.80,216.80"/>
    </edge>
    <edge id=":g11_0" function="internal">
        <lane id=":g11_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="678.40,307.20 678.05,304.75 677.00,303.00 676.80,302.88"/>
    </edge>
    <edge id=":g11_1" function="internal">
        <lane id=":g11_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="678.40,307.20 678.40,292.80"/>
    </edge>
    <edge id=":g11_2" function="internal">
        <lane id=":g11_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="678.40,307.20 678.95,303.35 679.04,303.20"/>
    </edge>
    <edge id=":g11_12" function="internal">
        <lane id=":g11_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="676.80,302.88 675.25,301.95 672.80,301.60"/>
    </edge>
    <edge id=":g11_13" function="internal">
        <lane id=":g11_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="679.04,303.20 680.60,300.60 683.35,298.95 687.20,298.40"/>
    </edge>
    <edge id=":g11_3" function="internal">
        <lane id=":g11_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="687.20,301.60 684.75,301.95 683.00,303.00 682.88,303.20"/>
    </edge>
    <edge id=":g11_4" function="internal">
        <lane id=":g11_4_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="687.20,301.60 672.80,301.60"/>
    </edge>
    <edge id=":g11_5" function="internal">
        <lane id=":g11_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="687.20,301.60 683.35,301.05 683.20,300.96"/>
    </edge>
    <edge id=":g11_14" function="internal">
        <lane id=":g11_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="682.88,303.20 681.95,304.75 681.60,307.20"/>
    </edge>
    <edge id=":g11_15" function="internal">
        <lane id=":g11_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="683.20,300.96 680.60,299.40 678.95,296.65 678.40,292.80"/>
    </edge>
    <edge id=":g11_6" function="internal">
        <lane id=":g11_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="681.60,292.80 681.95,295.25 683.00,297.00 683.20,297.12"/>
    </edge>
    <edge id=":g11_7" function="internal">
        <lane id=":g11_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="681.60,292.80 681.60,307.20"/>
    </edge>
    <edge id=":g11_8" function="internal">
        <lane id=":g11_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="681.60,292.80 681.05,296.65 680.96,296.80"/>
    </edge>
    <edge id=":g11_16" function="internal">
        <lane id=":g11_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="683.20,297.12 684.75,298.05 687.20,298.40"/>
    </edge>
    <edge id=":g11_17" function="internal">
        <lane id=":g11_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="680.96,296.80 679.40,299.40 676.65,301.05 672.80,301.60"/>
    </edge>
    <edge id=":g11_9" function="internal">
        <lane id=":g11_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="672.80,298.40 675.25,298.05 677.00,297.00 677.12,296.80"/>
    </edge>
    <edge id=":g11_10" function="internal">
        <lane id=":g11_10_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="672.80,298.40 687.20,298.40"/>
    </edge>
    <edge id=":g11_11" function="internal">
        <lane id=":g11_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="672.80,298.40 676.65,298.95 676.80,299.04"/>
    </edge>
    <edge id=":g11_18" function="internal">
        <lane id=":g11_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="677.12,296.80 678.05,295.25 678.40,292.80"/>
    </edge>
    <edge id=":g11_19" function="internal">
        <lane id=":g11_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="676.80,299.04 679.40,300.60 681.05,303.35 681.60,307.20"/>
    </edge>
    <edge id=":g11_c0" function="crossing" crossingEdges="g11_g12 g12_g11">
        <lane id=":g11_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="683.20,305.20 676.80,305.20" outlineShape="683.20,307.20 676.80,307.20 672.80,303.20 672.80,305.20 674.80,307.20 676.80,307.20 672.80,303.20 687.20,303.20 685.98,303.31 684.98,303.64 684.20,304.20 683.64,304.98 683.31,305.98"/>
    </edge>
    <edge id=":g11_c1" function="crossing" crossingEdges="g11_g21 g21_g11">
        <lane id=":g11_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="685.20,296.80 685.20,303.20" outlineShape="687.20,296.80 687.20,303.20 683.20,307.20 685.20,307.20 687.20,305.20 687.20,303.20 683.20,307.20 683.20,292.80 683.31,294.02 683.64,295.02 684.20,295.80 684.98,296.36 685.98,296.69"/>
    </edge>
    <edge id=":g11_c2" function="crossing" crossingEdges="g11_g10 g10_g11">
        <lane id=":g11_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="676.80,294.80 683.20,294.80" outlineShape="676.80,292.80 683.20,292.80 687.20,296.80 687.20,294.80 685.20,292.80 683.20,292.80 687.20,296.80 672.80,296.80 674.02,296.69 675.02,296.36 675.80,295.80 676.36,295.02 676.69,294.02"/>
    </edge>
    <edge id=":g11_c3" function="crossing" crossingEdges="g11_g01 g01_g11">
        <lane id=":g11_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="674.80,303.20 674.80,296.80" outlineShape="672.80,303.20 672.80,296.80 676.80,292.80 674.80,292.80 672.80,294.80 672.80,296.80 676.80,292.80 676.80,307.20 676.69,305.98 676.36,304.98 675.80,304.20 675.02,303.64 674.02,303.31"/>
    </edge>
    <edge id=":g11_w0" function="walkingarea">
        <lane id=":g11_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="672.80,303.20 672.80,305.20 674.80,307.20 676.80,307.20 676.69,305.98 676.36,304.98 675.80,304.20 675.02,303.64 674.02,303.31"/>
    </edge>
    <edge id=":g11_w1" function="walkingarea">
        <lane id=":g11_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="683.20,307.20 685.20,307.20 687.20,305.20 687.20,303.20 685.98,303.31 684.98,303.64 684.20,304.20 683.64,304.98 683.31,305.98"/>
    </edge>
    <edge id=":g11_w2" function="walkingarea">
        <lane id=":g11_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="687.20,296.80 687.20,294.80 685.20,292.80 683.20,292.80 683.31,294.02 683.64,295.02 684.20,295.80 684.98,296.36 685.98,296.69"/>
    </edge>
    <edge id=":g11_w3" function="walkingarea">
        <lane id=":g11_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="676.80,292.80 674.80,292.80 672.80,294.80 672.80,296.80 674.02,296.69 675.02,296.36 675.80,295.80 676.36,295.02 676.69,294.02"/>
    </edge>
    <edge id=":g12_0" function="internal">
        <lane id=":g12_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="687.20,381.60 672.80,381.60"/>
    </edge>
    <edge id=":g12_1" function="internal">
        <lane id=":g12_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="687.20,381.60 683.35,381.05 683.20,380.96"/>
    </edge>
    <edge id=":g12_6" function="internal">
        <lane id=":g12_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="683.20,380.96 680.60,379.40 678.95,376.65 678.40,372.80"/>
    </edge>
    <edge id=":g12_2" function="internal">
        <lane id=":g12_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="681.60,372.80 681.95,375.25 683.00,377.00 684.75,378.05 687.20,378.40"/>
    </edge>
    <edge id=":g12_3" function="internal">
        <lane id=":g12_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="681.60,372.80 681.05,376.65 679.40,379.40 676.65,381.05 672.80,381.60"/>
    </edge>
    <edge id=":g12_4" function="internal">
        <lane id=":g12_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="672.80,378.40 675.25,378.05 677.00,377.00 677.12,376.80"/>
    </edge>
    <edge id=":g12_5" function="internal">
        <lane id=":g12_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="672.80,378.40 687.20,378.40"/>
    </edge>
    <edge id=":g12_7" function="internal">
        <lane id=":g12_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="677.12,376.80 678.05,375.25 678.40,372.80"/>
    </edge>
    <edge id=":g12_c0" function="crossing" crossingEdges="g12_g22 g22_g12">
        <lane id=":g12_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="685.20,376.80 685.20,383.20" outlineShape="687.20,376.80 687.20,383.20 683.20,383.20 683.20,372.80 683.31,374.02 683.64,375.02 684.20,375.80 684.98,376.36 685.98,376.69"/>
    </edge>
    <edge id=":g12_c1" function="crossing" crossingEdges="g12_g11 g11_g12">
        <lane id=":g12_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="676.80,374.80 683.20,374.80" outlineShape="676.80,372.80 683.20,372.80 687.20,376.80 687.20,374.80 685.20,372.80 683.20,372.80 687.20,376.80 672.80,376.80 674.02,376.69 675.02,376.36 675.80,375.80 676.36,375.02 676.69,374.02"/>
    </edge>
    <edge id=":g12_c2" function="crossing" crossingEdges="g12_g02 g02_g12">
        <lane id=":g12_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="674.80,383.20 674.80,376.80" outlineShape="672.80,383.20 672.80,376.80 676.80,372.80 674.80,372.80 672.80,374.80 672.80,376.80 676.80,372.80 676.80,383.20"/>
    </edge>
    <edge id=":g12_w0" function="walkingarea">
        <lane id=":g12_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="676.80,383.20 672.80,383.20 672.80,385.20 687.20,385.20 687.20,383.20 683.20,383.20"/>
    </edge>
    <edge id=":g12_w1" function="walkingarea">
        <lane id=":g12_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="687.20,376.80 687.20,374.80 685.20,372.80 683.20,372.80 683.31,374.02 683.64,375.02 684.20,375.80 684.98,376.36 685.98,376.69"/>
    </edge>
    <edge id=":g12_w2" function="walkingarea">
        <lane id=":g12_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="676.80,372.80 674.80,372.80 672.80,374.80 672.80,376.80 674.02,376.69 675.02,376.36 675.80,375.80 676.36,375.02 676.69,374.02"/>
    </edge>
    <edge id=":g20_0" function="internal">
        <lane id=":g20_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="758.40,225.20 758.17,223.62 757.50,222.50 756.38,221.82 754.80,221.60"/>
    </edge>
    <edge id=":g20_1" function="internal">
        <lane id=":g20_1_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="754.80,218.40 757.77,218.82 759.90,220.10 761.18,222.23 761.60,225.20"/>
    </edge>
    <edge id=":g20_c0" function="crossing" crossingEdges="g20_g21 g21_g20">
        <lane id=":g20_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="763.20,223.20 756.80,223.20" outlineShape="763.20,225.20 756.80,225.20 754.80,223.20 754.80,225.20 756.75,225.20 756.80,221.20 763.20,221.20 764.64,221.20 764.04,219.42 762.60,217.40 760.58,215.96 757.98,215.09 754.80,214.80 754.80,216.80 757.37,217.03 759.47,217.73 761.10,218.90 762.27,220.53 762.97,222.63"/>
    </edge>
    <edge id=":g20_w0" function="walkingarea">
        <lane id=":g20_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="754.80,223.20 754.80,225.20 756.80,225.20 756.74,224.59 756.58,224.09 756.30,223.70 755.91,223.42 755.41,223.26"/>
    </edge>
    <edge id=":g20_w1" function="walkingarea">
        <lane id=":g20_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="763.20,225.20 765.20,225.20 764.91,222.02 764.04,219.42 762.60,217.40 760.58,215.96 757.98,215.09 754.80,214.80 754.80,216.80 757.37,217.03 759.47,217.73 761.10,218.90 762.27,220.53 762.97,222.63"/>
    </edge>
    <edge id=":g21_0" function="internal">
        <lane id=":g21_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="758.40,307.20 758.05,304.75 757.00,303.00 756.80,302.88"/>
    </edge>
    <edge id=":g21_1" function="internal">
        <lane id=":g21_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="758.40,307.20 758.40,292.80"/>
    </edge>
    <edge id=":g21_6" function="internal">
        <lane id=":g21_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="756.80,302.88 755.25,301.95 752.80,301.60"/>
    </edge>
    <edge id=":g21_2" function="internal">
        <lane id=":g21_2_0" index="0" disallow="pedestrian" speed="8.33" length="14.40" width="3.20" shape="761.60,292.80 761.60,307.20"/>
    </edge>
    <edge id=":g21_3" function="internal">
        <lane id=":g21_3_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="761.60,292.80 761.05,296.65 760.96,296.80"/>
    </edge>
    <edge id=":g21_7" function="internal">
        <lane id=":g21_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="760.96,296.80 759.40,299.40 756.65,301.05 752.80,301.60"/>
    </edge>
    <edge id=":g21_4" function="internal">
        <lane id=":g21_4_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="752.80,298.40 755.25,298.05 757.00,297.00 758.05,295.25 758.40,292.80"/>
    </edge>
    <edge id=":g21_5" function="internal">
        <lane id=":g21_5_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" width="3.20" shape="752.80,298.40 756.65,298.95 759.40,300.60 761.05,303.35 761.60,307.20"/>
    </edge>
    <edge id=":g21_c0" function="crossing" crossingEdges="g21_g22 g22_g21">
        <lane id=":g21_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="763.20,305.20 756.80,305.20" outlineShape="763.20,307.20 756.80,307.20 752.80,303.20 752.80,305.20 754.80,307.20 756.80,307.20 752.80,303.20 763.20,303.20"/>
    </edge>
    <edge id=":g21_c1" function="crossing" crossingEdges="g21_g20 g20_g21">
        <lane id=":g21_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="756.80,294.80 763.20,294.80" outlineShape="756.80,292.80 763.20,292.80 763.20,296.80 752.80,296.80 754.02,296.69 755.02,296.36 755.80,295.80 756.36,295.02 756.69,294.02"/>
    </edge>
    <edge id=":g21_c2" function="crossing" crossingEdges="g21_g11 g11_g21">
        <lane id=":g21_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="754.80,303.20 754.80,296.80" outlineShape="752.80,303.20 752.80,296.80 756.80,292.80 754.80,292.80 752.80,294.80 752.80,296.80 756.80,292.80 756.80,307.20 756.69,305.98 756.36,304.98 755.80,304.20 755.02,303.64 754.02,303.31"/>
    </edge>
    <edge id=":g21_w0" function="walkingarea">
        <lane id=":g21_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="752.80,303.20 752.80,305.20 754.80,307.20 756.80,307.20 756.69,305.98 756.36,304.98 755.80,304.20 755.02,303.64 754.02,303.31"/>
    </edge>
    <edge id=":g21_w1" function="walkingarea">
        <lane id=":g21_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="763.20,303.20 763.20,307.20 765.20,307.20 765.20,292.80 763.20,292.80 763.20,296.80"/>
    </edge>
    <edge id=":g21_w2" function="walkingarea">
        <lane id=":g21_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="756.80,292.80 754.80,292.80 752.80,294.80 752.80,296.80 754.02,296.69 755.02,296.36 755.80,295.80 756.36,295.02 756.69,294.02"/>
    </edge>
    <edge id=":g22_0" function="internal">
        <lane id=":g22_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="761.60,374.80 761.17,377.78 759.90,379.90 757.78,381.18 754.80,381.60"/>
    </edge>
    <edge id=":g22_1" function="internal">
        <lane id=":g22_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="754.80,378.40 756.37,378.18 757.50,377.50 758.17,376.38 758.40,374.80"/>
    </edge>
    <edge id=":g22_c0" function="crossing" crossingEdges="g22_g21 g21_g22">
        <lane id=":g22_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="756.80,376.80 763.20,376.80" outlineShape="756.80,374.80 763.20,374.80 764.64,378.80 764.91,377.98 765.20,374.80 763.20,374.80 763.20,378.80 756.80,378.80 754.80,376.80 755.41,376.74 755.91,376.58 756.30,376.30 756.58,375.91 756.74,375.41"/>
    </edge>
    <edge id=":g22_w0" function="walkingarea">
        <lane id=":g22_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="754.80,383.20 754.80,385.20 757.98,384.91 760.58,384.04 762.60,382.60 764.04,380.58 764.91,377.98 765.20,374.80 763.20,374.80 762.97,377.37 762.27,379.47 761.10,381.10 759.47,382.27 757.37,382.97"/>
    </edge>
    <edge id=":g22_w1" function="walkingarea">
        <lane id=":g22_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="756.80,374.80 754.80,374.80 754.80,376.80 755.41,376.74 755.91,376.58 756.30,376.30 756.58,375.91 756.74,375.41"/>
    </edge>
    <edge id=":h0_0" function="internal">
        <lane id=":h0_0_0" index="0" disallow="pedestrian bicycle" speed="7.89" length="10.69" width="3.20" shape="532.18,302.83 530.03,303.07 528.07,304.26 526.30,306.40 524.74,309.48"/>
    </edge>
    <edge id=":h0_1" function="internal">
        <lane id=":h0_1_0" index="0" disallow="pedestrian bicycle" speed="12.17" length="21.35" width="3.20" shape="532.18,302.83 524.64,301.73 518.91,300.13 515.00,298.03 512.91,295.42"/>
        <lane id=":h0_1_1" index="1" disallow="pedestrian bicycle" speed="11.60" length="19.33" width="3.20" shape="532.18,302.83 526.18,301.79 521.46,300.00 518.02,297.47 515.87,294.19"/>
    </edge>
    <edge id=":h0_3" function="internal">
        <lane id=":h0_3_0" index="0" disallow="pedestrian bicycle" speed="7.78" length="10.36" width="3.20" shape="524.74,290.52 526.28,293.60 527.96,295.75 529.80,296.95 531.77,297.21"/>
    </edge>
    <edge id=":h0_4" function="internal">
        <lane id=":h0_4_0" index="0" disallow="pedestrian bicycle" speed="14.58" length="19.81" width="3.20" shape="524.74,290.52 526.77,295.95 527.45,300.00 526.77,304.05 524.74,309.48"/>
        <lane id=":h0_4_1" index="1" disallow="pedestrian bicycle" speed="13.63" length="17.25" width="3.20" shape="521.78,291.75 523.55,296.47 524.15,300.00 523.55,303.53 521.78,308.25"/>
        <lane id=":h0_4_2" index="2" disallow="pedestrian bicycle" speed="12.61" length="14.69" width="3.20" shape="518.82,292.97 520.33,296.99 520.84,300.00 520.33,303.01 518.82,307.03"/>
    </edge>
    <edge id=":h0_7" function="internal">
        <lane id=":h0_7_0" index="0" disallow="pedestrian bicycle" speed="8.84" length="7.02" width="3.20" shape="509.95,303.36 510.67,301.44 510.92,300.00 510.67,298.56 509.95,296.64"/>
        <lane id=":h0_7_1" index="1" disallow="pedestrian bicycle" speed="10.25" length="9.58" width="3.20" shape="512.91,304.58 513.89,301.96 514.22,300.00 513.89,298.04 512.91,295.42"/>
    </edge>
    <edge id=":h0_9" function="internal">
        <lane id=":h0_9_0" index="0" disallow="pedestrian bicycle" speed="11.49" length="3.35" width="3.20" shape="515.87,305.81 517.69,303.00"/>
    </edge>
    <edge id=":h0_10" function="internal">
        <lane id=":h0_10_0" index="0" disallow="pedestrian bicycle" speed="11.49" length="15.60" width="3.20" shape="517.69,303.00 517.99,302.53 521.35,300.01 525.95,298.23 531.77,297.21"/>
    </edge>
    <edge id=":h1_0" function="internal">
        <lane id=":h1_0_0" index="0" disallow="pedestrian bicycle" speed="5.51" length="9.56" width="3.20" shape="469.38,443.23 468.56,446.13 469.00,447.85 470.69,448.39 473.63,447.76"/>
    </edge>
    <edge id=":h1_1" function="internal">
        <lane id=":h1_1_0" index="0" disallow="pedestrian bicycle" speed="17.80" length="29.78" width="3.20" shape="469.38,443.23 465.38,451.59 461.03,458.18 456.33,463.00 451.29,466.04"/>
        <lane id=":h1_1_1" index="1" disallow="pedestrian bicycle" speed="17.05" length="27.28" width="3.20" shape="466.42,442.01 462.72,449.80 458.76,455.91 454.54,460.34 450.06,463.09"/>
        <lane id=":h1_1_2" index="2" disallow="pedestrian bicycle" speed="16.26" length="24.78" width="3.20" shape="463.46,440.78 460.06,448.01 456.49,453.64 452.75,457.68 448.84,460.13"/>
    </edge>
    <edge id=":h1_4" function="internal">
        <lane id=":h1_4_0" index="0" disallow="pedestrian bicycle" speed="13.63" length="17.29" width="3.20" shape="445.17,451.26 447.37,449.71 449.68,446.83 452.09,442.63 454.59,437.11"/>
        <lane id=":h1_4_1" index="1" disallow="pedestrian bicycle" speed="14.56" length="19.78" width="3.20" shape="446.39,454.22 449.16,452.36 451.95,449.10 454.74,444.42 457.55,438.34"/>
        <lane id=":h1_4_2" index="2" disallow="pedestrian bicycle" speed="14.95" length="20.88" width="3.20" shape="446.39,454.22 450.92,451.79 454.78,448.54 457.97,444.46 460.51,439.56"/>
    </edge>
    <edge id=":h1_7" function="internal">
        <lane id=":h1_7_0" index="0" disallow="pedestrian bicycle" speed="20.84" length="27.66" width="3.20" shape="447.62,457.17 473.63,447.76"/>
    </edge>
    <edge id=":h2_0" function="internal">
        <lane id=":h2_0_0" index="0" disallow="pedestrian bicycle" speed="12.34" length="14.07" width="3.20" shape="306.73,525.87 302.88,527.32 300.00,527.80 297.12,527.32 293.27,525.87"/>
        <lane id=":h2_0_1" index="1" disallow="pedestrian bicycle" speed="11.20" length="11.51" width="3.20" shape="305.51,522.92 302.35,524.10 300.00,524.50 297.65,524.10 294.49,522.92"/>
        <lane id=":h2_0_2" index="2" disallow="pedestrian bicycle" speed="9.93" length="8.95" width="3.20" shape="304.28,519.96 301.83,520.88 300.00,521.19 298.17,520.88 295.72,519.96"/>
    </edge>
    <edge id=":h2_3" function="internal">
        <lane id=":h2_3_0" index="0" disallow="pedestrian bicycle" speed="4.22" length="1.28" width="3.20" shape="299.39,511.09 299.74,511.22 300.00,511.26 300.26,511.22 300.61,511.09"/>
        <lane id=":h2_3_1" index="1" disallow="pedestrian bicycle" speed="6.69" length="3.84" width="3.20" shape="298.16,514.05 299.22,514.44 300.00,514.57 300.78,514.44 301.84,514.05"/>
        <lane id=":h2_3_2" index="2" disallow="pedestrian bicycle" speed="8.46" length="6.39" width="3.20" shape="296.94,517.00 298.69,517.66 300.00,517.88 301.31,517.66 303.06,517.00"/>
    </edge>
    <edge id=":h3_0" function="internal">
        <lane id=":h3_0_0" index="0" disallow="pedestrian bicycle" speed="12.23" length="13.83" width="3.20" shape="145.02,464.51 141.89,462.87 139.26,460.74 137.13,458.11 135.49,454.98"/>
        <lane id=":h3_0_1" index="1" disallow="pedestrian bicycle" speed="11.10" length="11.32" width="3.20" shape="146.24,461.56 143.69,460.21 141.53,458.47 139.79,456.31 138.44,453.76"/>
        <lane id=":h3_0_2" index="2" disallow="pedestrian bicycle" speed="9.84" length="8.80" width="3.20" shape="147.47,458.60 145.48,457.56 143.80,456.20 142.44,454.52 141.40,452.53"/>
    </edge>
    <edge id=":h3_3" function="internal">
        <lane id=":h3_3_0" index="0" disallow="pedestrian bicycle" speed="4.19" length="1.26" width="3.20" shape="150.27,448.86 150.42,449.15 150.61,449.39 150.85,449.58 151.14,449.73"/>
        <lane id=":h3_3_1" index="1" disallow="pedestrian bicycle" speed="6.63" length="3.77" width="3.20" shape="147.31,450.09 147.76,450.94 148.34,451.66 149.06,452.24 149.91,452.69"/>
        <lane id=":h3_3_2" index="2" disallow="pedestrian bicycle" speed="8.39" length="6.29" width="3.20" shape="144.36,451.31 145.10,452.73 146.07,453.93 147.27,454.90 148.69,455.64"/>
    </edge>
    <edge id=":h4_0" function="internal">
        <lane id=":h4_0_0" index="0" disallow="pedestrian bicycle" speed="12.34" length="14.07" width="3.20" shape="74.13,306.73 72.68,302.88 72.20,300.00 72.68,297.12 74.13,293.27"/>
        <lane id=":h4_0_1" index="1" disallow="pedestrian bicycle" speed="11.20" length="11.51" width="3.20" shape="77.08,305.51 75.90,302.35 75.50,300.00 75.90,297.65 77.08,294.49"/>
        <lane id=":h4_0_2" index="2" disallow="pedestrian bicycle" speed="9.93" length="8.95" width="3.20" shape="80.04,304.28 79.12,301.83 78.81,300.00 79.12,298.17 80.04,295.72"/>
    </edge>
    <edge id=":h4_3" function="internal">
        <lane id=":h4_3_0" index="0" disallow="pedestrian bicycle" speed="4.22" length="1.28" width="3.20" shape="88.91,299.39 88.78,299.74 88.74,300.00 88.78,300.26 88.91,300.61"/>
        <lane id=":h4_3_1" index="1" disallow="pedestrian bicycle" speed="6.69" length="3.84" width="3.20" shape="85.95,298.16 85.56,299.22 85.43,300.00 85.56,300.78 85.95,301.84"/>
        <lane id=":h4_3_2" index="2" disallow="pedestrian bicycle" speed="8.46" length="6.39" width="3.20" shape="83.00,296.94 82.34,298.69 82.12,300.00 82.34,301.31 83.00,303.06"/>
    </edge>
    <edge id=":h5_0" function="internal">
        <lane id=":h5_0_0" index="0" disallow="pedestrian bicycle" speed="4.19" length="1.26" width="3.20" shape="151.14,150.27 150.85,150.42 150.61,150.61 150.42,150.85 150.27,151.14"/>
        <lane id=":h5_0_1" index="1" disallow="pedestrian bicycle" speed="6.63" length="3.77" width="3.20" shape="149.91,147.31 149.06,147.76 148.34,148.34 147.76,149.06 147.31,149.91"/>
        <lane id=":h5_0_2" index="2" disallow="pedestrian bicycle" speed="8.39" length="6.29" width="3.20" shape="148.69,144.36 147.27,145.10 146.07,146.07 145.10,147.27 144.36,148.69"/>
    </edge>
    <edge id=":h5_3" function="internal">
        <lane id=":h5_3_0" index="0" disallow="pedestrian bicycle" speed="12.23" length="13.83" width="3.20" shape="135.49,145.02 137.13,141.89 139.26,139.26 141.89,137.13 145.02,135.49"/>
        <lane id=":h5_3_1" index="1" disallow="pedestrian bicycle" speed="11.10" length="11.32" width="3.20" shape="138.44,146.24 139.79,143.69 141.53,141.53 143.69,139.79 146.24,138.44"/>
        <lane id=":h5_3_2" index="2" disallow="pedestrian bicycle" speed="9.84" length="8.80" width="3.20" shape="141.40,147.47 142.44,145.48 143.80,143.80 145.48,142.44 147.47,141.40"/>
    </edge>
    <edge id=":h6_0" function="internal">
        <lane id=":h6_0_0" index="0" disallow="pedestrian bicycle" speed="4.22" length="1.28" width="3.20" shape="300.61,88.91 300.26,88.78 300.00,88.74 299.74,88.78 299.39,88.91"/>
        <lane id=":h6_0_1" index="1" disallow="pedestrian bicycle" speed="6.69" length="3.84" width="3.20" shape="301.84,85.95 300.78,85.56 300.00,85.43 299.22,85.56 298.16,85.95"/>
        <lane id=":h6_0_2" index="2" disallow="pedestrian bicycle" speed="8.46" length="6.39" width="3.20" shape="303.06,83.00 301.31,82.34 300.00,82.12 298.69,82.34 296.94,83.00"/>
    </edge>
    <edge id=":h6_3" function="internal">
        <lane id=":h6_3_0" index="0" disallow="pedestrian bicycle" speed="12.34" length="14.07" width="3.20" shape="293.27,74.13 297.12,72.68 300.00,72.20 302.88,72.68 306.73,74.13"/>
        <lane id=":h6_3_1" index="1" disallow="pedestrian bicycle" speed="11.20" length="11.51" width="3.20" shape="294.49,77.08 297.65,75.90 300.00,75.50 302.35,75.90 305.51,77.08"/>
        <lane id=":h6_3_2" index="2" disallow="pedestrian bicycle" speed="9.93" length="8.95" width="3.20" shape="295.72,80.04 298.17,79.12 300.00,78.81 301.83,79.12 304.28,80.04"/>
    </edge>
    <edge id=":h7_0" function="internal">
        <lane id=":h7_0_0" index="0" disallow="pedestrian bicycle" speed="13.63" length="17.29" width="3.20" shape="454.59,162.89 452.09,157.37 449.68,153.17 447.37,150.29 445.17,148.74"/>
        <lane id=":h7_0_1" index="1" disallow="pedestrian bicycle" speed="14.56" length="19.78" width="3.20" shape="457.55,161.66 454.74,155.58 451.95,150.90 449.16,147.64 446.39,145.78"/>
        <lane id=":h7_0_2" index="2" disallow="pedestrian bicycle" speed="15.43" length="22.27" width="3.20" shape="460.51,160.44 457.40,153.78 454.22,148.63 450.96,144.98 447.62,142.83"/>
    </edge>
    <edge id=":h7_3" function="internal">
        <lane id=":h7_3_0" index="0" disallow="pedestrian bicycle" speed="5.51" length="9.56" width="3.20" shape="473.63,152.24 470.69,151.61 469.00,152.15 468.56,153.87 469.38,156.77"/>
    </edge>
    <edge id=":h7_4" function="internal">
        <lane id=":h7_4_0" index="0" disallow="pedestrian bicycle" speed="20.84" length="28.20" width="3.20" shape="473.63,152.24 469.05,151.78 462.59,151.94 454.54,151.37 445.17,148.74"/>
        <lane id=":h7_4_1" index="1" disallow="pedestrian bicycle" speed="20.84" length="28.20" width="3.20" shape="473.63,152.24 469.19,151.30 463.08,150.41 455.44,148.82 446.39,145.78"/>
        <lane id=":h7_4_2" index="2" disallow="pedestrian bicycle" speed="20.84" length="28.20" width="3.20" shape="473.63,152.24 447.62,142.83"/>
    </edge>
    <edge id=":h7_7" function="internal">
        <lane id=":h7_7_0" index="0" disallow="pedestrian bicycle" speed="17.80" length="29.78" width="3.20" shape="451.29,133.96 456.33,137.00 461.03,141.82 465.38,148.41 469.38,156.77"/>
        <lane id=":h7_7_1" index="1" disallow="pedestrian bicycle" speed="17.05" length="27.28" width="3.20" shape="450.06,136.91 454.54,139.66 458.76,144.09 462.72,150.20 466.42,157.99"/>
        <lane id=":h7_7_2" index="2" disallow="pedestrian bicycle" speed="16.26" length="24.78" width="3.20" shape="448.84,139.87 452.75,142.32 456.49,146.36 460.06,151.99 463.46,159.22"/>
    </edge>

    <edge id="g00_g01" from="g00" to="g01" priority="1">
        <lane id="g00_g01_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="604.20,227.20 604.20,292.80"/>
        <lane id="g00_g01_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="601.60,227.20 601.60,292.80"/>
    </edge>
    <edge id="g00_g10" from="g00" to="g10" priority="1">
        <lane id="g00_g10_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="607.20,215.80 672.80,215.80"/>
        <lane id="g00_g10_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="607.20,218.40 672.80,218.40"/>
    </edge>
    <edge id="g00_h7" from="g00" to="h7" priority="2" shape="600.00,220.00 560.00,180.00 455.60,144.40">
        <lane id="g00_h7_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="137.18" width="3.20" shape="592.25,214.52 559.13,181.39 473.63,152.24"/>
    </edge>
    <edge id="g01_g00" from="g01" to="g00" priority="1">
        <lane id="g01_g00_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="595.80,292.80 595.80,227.20"/>
        <lane id="g01_g00_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="598.40,292.80 598.40,227.20"/>
    </edge>
    <edge id="g01_g02" from="g01" to="g02" priority="1">
        <lane id="g01_g02_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="604.20,307.20 604.20,372.80"/>
        <lane id="g01_g02_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="601.60,307.20 601.60,372.80"/>
    </edge>
    <edge id="g01_g11" from="g01" to="g11" priority="1">
        <lane id="g01_g11_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="607.20,295.80 672.80,295.80"/>
        <lane id="g01_g11_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="607.20,298.40 672.80,298.40"/>
    </edge>
    <edge id="g01_h0" from="g01" to="h0" priority="2" shape="600.00,300.00 560.00,304.00 520.00,300.00">
        <lane id="g01_h0_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="60.80" width="3.20" shape="592.68,302.34 560.00,305.61 532.18,302.83"/>
    </edge>
    <edge id="g02_g01" from="g02" to="g01" priority="1">
        <lane id="g02_g01_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="595.80,372.80 595.80,307.20"/>
        <lane id="g02_g01_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="598.40,372.80 598.40,307.20"/>
    </edge>
    <edge id="g02_g12" from="g02" to="g12" priority="1">
        <lane id="g02_g12_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="607.20,375.80 672.80,375.80"/>
        <lane id="g02_g12_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="607.20,378.40 672.80,378.40"/>
    </edge>
    <edge id="g10_g00" from="g10" to="g00" priority="1">
        <lane id="g10_g00_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="672.80,224.20 607.20,224.20"/>
        <lane id="g10_g00_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="672.80,221.60 607.20,221.60"/>
    </edge>
    <edge id="g10_g11" from="g10" to="g11" priority="1">
        <lane id="g10_g11_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="684.20,227.20 684.20,292.80"/>
        <lane id="g10_g11_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="681.60,227.20 681.60,292.80"/>
    </edge>
    <edge id="g10_g20" from="g10" to="g20" priority="1">
        <lane id="g10_g20_0" index="0" allow="pedestrian" speed="8.33" length="67.60" width="2.00" shape="687.20,215.80 754.80,215.80"/>
        <lane id="g10_g20_1" index="1" disallow="pedestrian" speed="8.33" length="67.60" width="3.20" shape="687.20,218.40 754.80,218.40"/>
    </edge>
    <edge id="g11_g01" from="g11" to="g01" priority="1">
        <lane id="g11_g01_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="672.80,304.20 607.20,304.20"/>
        <lane id="g11_g01_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="672.80,301.60 607.20,301.60"/>
    </edge>
    <edge id="g11_g10" from="g11" to="g10" priority="1">
        <lane id="g11_g10_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="675.80,292.80 675.80,227.20"/>
        <lane id="g11_g10_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="678.40,292.80 678.40,227.20"/>
    </edge>
    <edge id="g11_g12" from="g11" to="g12" priority="1">
        <lane id="g11_g12_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="684.20,307.20 684.20,372.80"/>
        <lane id="g11_g12_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="681.60,307.20 681.60,372.80"/>
    </edge>
    <edge id="g11_g21" from="g11" to="g21" priority="1">
        <lane id="g11_g21_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="687.20,295.80 752.80,295.80"/>
        <lane id="g11_g21_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="687.20,298.40 752.80,298.40"/>
    </edge>
    <edge id="g12_g02" from="g12" to="g02" priority="1">
        <lane id="g12_g02_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="672.80,384.20 607.20,384.20"/>
        <lane id="g12_g02_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="672.80,381.60 607.20,381.60"/>
    </edge>
    <edge id="g12_g11" from="g12" to="g11" priority="1">
        <lane id="g12_g11_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="675.80,372.80 675.80,307.20"/>
        <lane id="g12_g11_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="678.40,372.80 678.40,307.20"/>
    </edge>
    <edge id="g12_g22" from="g12" to="g22" priority="1">
        <lane id="g12_g22_0" index="0" allow="pedestrian" speed="8.33" length="67.60" width="2.00" shape="687.20,375.80 754.80,375.80"/>
        <lane id="g12_g22_1" index="1" disallow="pedestrian" speed="8.33" length="67.60" width="3.20" shape="687.20,378.40 754.80,378.40"/>
    </edge>
    <edge id="g20_g10" from="g20" to="g10" priority="1">
        <lane id="g20_g10_0" index="0" allow="pedestrian" speed="8.33" length="67.60" width="2.00" shape="754.80,224.20 687.20,224.20"/>
        <lane id="g20_g10_1" index="1" disallow="pedestrian" speed="8.33" length="67.60" width="3.20" shape="754.80,221.60 687.20,221.60"/>
    </edge>
    <edge id="g20_g21" from="g20" to="g21" priority="1">
        <lane id="g20_g21_0" index="0" allow="pedestrian" speed="8.33" length="67.60" width="2.00" shape="764.20,225.20 764.20,292.80"/>
        <lane id="g20_g21_1" index="1" disallow="pedestrian" speed="8.33" length="67.60" width="3.20" shape="761.60,225.20 761.60,292.80"/>
    </edge>
    <edge id="g21_g11" from="g21" to="g11" priority="1">
        <lane id="g21_g11_0" index="0" allow="pedestrian" speed="8.33" length="65.60" width="2.00" shape="752.80,304.20 687.20,304.20"/>
        <lane id="g21_g11_1" index="1" disallow="pedestrian" speed="8.33" length="65.60" width="3.20" shape="752.80,301.60 687.20,301.60"/>
    </edge>
    <edge id="g21_g20" from="g21" to="g20" priority="1">
        <lane id="g21_g20_0" index="0" allow="pedestrian" speed="8.33" length="67.60" width="2.00" shape="755.80,292.80 755.80,225.20"/>
        <lane id="g21_g20_1" index="1" disallow="pedestrian" speed="8.33" length="67.60" width="3.20" shape="758.40,292.80 758.40,225.20"/>
    </edge>
    <edge id="g21_g22" from="g21" to="g22" priority="1">
        <lane id="g21_g22_0" index="0" allow="pedestrian" speed="8.33" length="67.60" width="2.00" shape="764.20,307.20 764.20,374.80"/>
        <lane id="g21_g22_1" index="1" disallow="pedestrian" speed="8.33" length="67.60" width="3.20" shape="761.60,307.20 761.60,374.80"/>
    </edge>
    <edge id="g22_g12" from="g22" to="g12" priority="1">
        <lane id="g22_g12_0" index="0" allow="pedestrian" speed="8.33" length="67.60" width="2.00" shape="754.80,384.20 687.20,384.20"/>
        <lane id="g22_g12_1" index="1" disallow="pedestrian" speed="8.33" length="67.60" width="3.20" shape="754.80,381.60 687.20,381.60"/>
    </edge>
    <edge id="g22_g21" from="g22" to="g21" priority="1">
        <lane id="g22_g21_0" index="0" allow="pedestrian" speed="8.33" length="67.60" width="2.00" shape="755.80,374.80 755.80,307.20"/>
        <lane id="g22_g21_1" index="1" disallow="pedestrian" speed="8.33" length="67.60" width="3.20" shape="758.40,374.80 758.40,307.20"/>
    </edge>
    <edge id="h0_g01" from="h0" to="g01" priority="2" shape="520.00,300.00 560.00,296.00 600.00,300.00">
        <lane id="h0_g01_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="60.83" width="3.20" shape="531.77,297.21 560.00,294.39 592.30,297.62"/>
    </edge>
    <edge id="h0_h1" from="h0" to="h1" priority="5">
        <lane id="h0_h1_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="144.76" width="3.20" shape="524.74,309.48 469.38,443.23"/>
        <lane id="h0_h1_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="144.76" width="3.20" shape="521.78,308.25 466.42,442.01"/>
        <lane id="h0_h1_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="144.76" width="3.20" shape="518.82,307.03 463.46,440.78"/>
    </edge>
    <edge id="h0_h7" from="h0" to="h7" priority="5">
        <lane id="h0_h7_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="144.76" width="3.20" shape="509.95,296.64 454.59,162.89"/>
        <lane id="h0_h7_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="144.76" width="3.20" shape="512.91,295.42 457.55,161.66"/>
        <lane id="h0_h7_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="144.76" width="3.20" shape="515.87,294.19 460.51,160.44"/>
    </edge>
    <edge id="h1_g02" from="h1" to="g02" priority="2" shape="455.60,455.60 560.00,420.00 600.00,380.00">
        <lane id="h1_g02_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="137.18" width="3.20" shape="473.63,447.76 559.13,418.61 592.25,385.48"/>
    </edge>
    <edge id="h1_h0" from="h1" to="h0" priority="5">
        <lane id="h1_h0_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="144.76" width="3.20" shape="454.59,437.11 509.95,303.36"/>
        <lane id="h1_h0_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="144.76" width="3.20" shape="457.55,438.34 512.91,304.58"/>
        <lane id="h1_h0_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="144.76" width="3.20" shape="460.51,439.56 515.87,305.81"/>
    </edge>
    <edge id="h1_h2" from="h1" to="h2" priority="5">
        <lane id="h1_h2_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="156.45" width="3.20" shape="451.29,466.04 306.73,525.87"/>
        <lane id="h1_h2_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="156.45" width="3.20" shape="450.06,463.09 305.51,522.92"/>
        <lane id="h1_h2_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="156.45" width="3.20" shape="448.84,460.13 304.28,519.96"/>
    </edge>
    <edge id="h2_h1" from="h2" to="h1" priority="5">
        <lane id="h2_h1_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="156.45" width="3.20" shape="300.61,511.09 445.17,451.26"/>
        <lane id="h2_h1_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="156.45" width="3.20" shape="301.84,514.05 446.39,454.22"/>
        <lane id="h2_h1_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="156.45" width="3.20" shape="303.06,517.00 447.62,457.17"/>
    </edge>
    <edge id="h2_h3" from="h2" to="h3" priority="5">
        <lane id="h2_h3_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="293.27,525.87 145.02,464.51"/>
        <lane id="h2_h3_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="294.49,522.92 146.24,461.56"/>
        <lane id="h2_h3_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="295.72,519.96 147.47,458.60"/>
    </edge>
    <edge id="h3_h2" from="h3" to="h2" priority="5">
        <lane id="h3_h2_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="151.14,449.73 299.39,511.09"/>
        <lane id="h3_h2_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="149.91,452.69 298.16,514.05"/>
        <lane id="h3_h2_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="148.69,455.64 296.94,517.00"/>
    </edge>
    <edge id="h3_h4" from="h3" to="h4" priority="5">
        <lane id="h3_h4_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="135.49,454.98 74.13,306.73"/>
        <lane id="h3_h4_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="138.44,453.76 77.08,305.51"/>
        <lane id="h3_h4_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="141.40,452.53 80.04,304.28"/>
    </edge>
    <edge id="h4_h3" from="h4" to="h3" priority="5">
        <lane id="h4_h3_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="88.91,300.61 150.27,448.86"/>
        <lane id="h4_h3_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="85.95,301.84 147.31,450.09"/>
        <lane id="h4_h3_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="83.00,303.06 144.36,451.31"/>
    </edge>
    <edge id="h4_h5" from="h4" to="h5" priority="5">
        <lane id="h4_h5_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="74.13,293.27 135.49,145.02"/>
        <lane id="h4_h5_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="77.08,294.49 138.44,146.24"/>
        <lane id="h4_h5_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="80.04,295.72 141.40,147.47"/>
    </edge>
    <edge id="h5_h4" from="h5" to="h4" priority="5">
        <lane id="h5_h4_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="150.27,151.14 88.91,299.39"/>
        <lane id="h5_h4_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="147.31,149.91 85.95,298.16"/>
        <lane id="h5_h4_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="144.36,148.69 83.00,296.94"/>
    </edge>
    <edge id="h5_h6" from="h5" to="h6" priority="5">
        <lane id="h5_h6_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="145.02,135.49 293.27,74.13"/>
        <lane id="h5_h6_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="146.24,138.44 294.49,77.08"/>
        <lane id="h5_h6_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="147.47,141.40 295.72,80.04"/>
    </edge>
    <edge id="h6_h5" from="h6" to="h5" priority="5">
        <lane id="h6_h5_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="299.39,88.91 151.14,150.27"/>
        <lane id="h6_h5_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="298.16,85.95 149.91,147.31"/>
        <lane id="h6_h5_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="160.45" width="3.20" shape="296.94,83.00 148.69,144.36"/>
    </edge>
    <edge id="h6_h7" from="h6" to="h7" priority="5">
        <lane id="h6_h7_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="156.45" width="3.20" shape="306.73,74.13 451.29,133.96"/>
        <lane id="h6_h7_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="156.45" width="3.20" shape="305.51,77.08 450.06,136.91"/>
        <lane id="h6_h7_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="156.45" width="3.20" shape="304.28,80.04 448.84,139.87"/>
    </edge>
    <edge id="h7_h0" from="h7" to="h0" priority="5">
        <lane id="h7_h0_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="144.76" width="3.20" shape="469.38,156.77 524.74,290.52"/>
        <lane id="h7_h0_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="144.76" width="3.20" shape="466.42,157.99 521.78,291.75"/>
        <lane id="h7_h0_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="144.76" width="3.20" shape="463.46,159.22 518.82,292.97"/>
    </edge>
    <edge id="h7_h6" from="h7" to="h6" priority="5">
        <lane id="h7_h6_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="156.45" width="3.20" shape="445.17,148.74 300.61,88.91"/>
        <lane id="h7_h6_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="156.45" width="3.20" shape="446.39,145.78 301.84,85.95"/>
        <lane id="h7_h6_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="156.45" width="3.20" shape="447.62,142.83 303.06,83.00"/>
    </edge>

    <tlLogic id="g11" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>

    <junction id="g00" type="priority" x="600.00" y="220.00" incLanes="g01_g00_0 g01_g00_1 g10_g00_0 g10_g00_1 :g00_w1_0 :g00_w2_0" intLanes=":g00_0_0 :g00_1_0 :g00_4_0 :g00_5_0 :g00_c0_0 :g00_c1_0" shape="594.80,227.20 605.20,227.20 605.42,226.09 605.70,225.70 606.09,225.42 606.59,225.26 607.20,225.20 607.20,214.80 603.37,214.76 600.15,214.64 597.55,214.45 595.55,214.17 594.16,213.82 593.39,213.39 591.12,215.65 592.88,217.57 593.98,219.20 594.57,220.76 594.80,222.46 594.83,224.54">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="100000" foes="111000" cont="0"/>
        <request index="2" response="010000" foes="110000" cont="1"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000011" foes="000111" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="g01" type="priority" x="600.00" y="300.00" incLanes="g02_g01_0 g02_g01_1 g11_g01_0 g11_g01_1 g00_g01_0 g00_g01_1 h0_g01_0 :g01_w1_0 :g01_w2_0 :g01_w3_0" intLanes=":g01_0_0 :g01_1_0 :g01_2_0 :g01_12_0 :g01_4_0 :g01_13_0 :g01_6_0 :g01_7_0 :g01_8_0 :g01_14_0 :g01_10_0 :g01_15_0 :g01_c0_0 :g01_c1_0 :g01_c2_0" shape="594.80,307.20 605.20,307.20 605.42,306.09 605.70,305.70 606.09,305.42 606.59,305.26 607.20,305.20 607.20,294.80 606.09,294.58 605.70,294.30 605.42,293.91 605.26,293.41 605.20,292.80 594.80,292.80 594.51,294.70 594.14,295.33 593.63,295.76 592.97,295.98 592.17,296.00 592.81,303.93 593.92,304.21 594.30,304.65 594.58,305.30 594.74,306.15">
        <request index="0"  response="000000000010000" foes="001000100010000" cont="0"/>
        <request index="1"  response="000111000110000" foes="101111100110000" cont="0"/>
        <request index="2"  response="010110011110000" foes="011110111110000" cont="0"/>
        <request index="3"  response="001000000000000" foes="011100010000000" cont="1"/>
        <request index="4"  response="000000000000000" foes="010100110000111" cont="0"/>
        <request index="5"  response="100111000000000" foes="110111110000110" cont="1"/>
        <request index="6"  response="010010000000000" foes="110010000000100" cont="0"/>
        <request index="7"  response="000110000111000" foes="101110000111100" cont="0"/>
        <request index="8"  response="000110000110111" foes="100110000110111" cont="0"/>
        <request index="9"  response="100000000000000" foes="100000000100010" cont="1"/>
        <request index="10" response="000000000000000" foes="010000111100110" cont="0"/>
        <request index="11" response="001000000011000" foes="001000110111110" cont="1"/>
        <request index="12" response="000000010000111" foes="000100010001111" cont="0"/>
        <request index="13" response="000010000111000" foes="000010001111100" cont="0"/>
        <request index="14" response="000000111000010" foes="000001111100010" cont="0"/>
    </junction>
    <junction id="g02" type="priority" x="600.00" y="380.00" incLanes="g12_g02_0 g12_g02_1 g01_g02_0 g01_g02_1 h1_g02_0 :g02_w1_0 :g02_w2_0" intLanes=":g02_0_0 :g02_1_0 :g02_4_0 :g02_3_0 :g02_c0_0 :g02_c1_0" shape="607.20,385.20 607.20,374.80 606.09,374.58 605.70,374.30 605.42,373.91 605.26,373.41 605.20,372.80 594.80,372.80 594.70,375.31 594.39,377.58 593.88,379.63 593.17,381.43 592.25,383.01 591.12,384.35 593.39,386.61 595.55,385.83 597.55,385.55 600.15,385.36 603.37,385.24">
        <request index="0" response="101100" foes="111100" cont="0"/>
        <request index="1" response="011000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100001" cont="1"/>
        <request index="3" response="010000" foes="010011" cont="0"/>
        <request index="4" response="000001" foes="001011" cont="0"/>
        <request index="5" response="000010" foes="000111" cont="0"/>
    </junction>
    <junction id="g10" type="priority" x="680.00" y="220.00" incLanes="g11_g10_0 g11_g10_1 g20_g10_0 g20_g10_1 g00_g10_0 g00_g10_1 :g10_w1_0 :g10_w2_0 :g10_w0_0" intLanes=":g10_0_0 :g10_1_0 :g10_6_0 :g10_3_0 :g10_4_0 :g10_7_0 :g10_c0_0 :g10_c1_0 :g10_c2_0" shape="674.80,227.20 685.20,227.20 685.42,226.09 685.70,225.70 686.09,225.42 686.59,225.26 687.20,225.20 687.20,214.80 672.80,214.80 672.80,225.20 673.91,225.42 674.30,225.70 674.58,226.09 674.74,226.59">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="g11" type="traffic_light" x="680.00" y="300.00" incLanes="g12_g11_0 g12_g11_1 g21_g11_0 g21_g11_1 g10_g11_0 g10_g11_1 g01_g11_0 g01_g11_1 :g11_w1_0 :g11_w2_0 :g11_w3_0 :g11_w0_0" intLanes=":g11_12_0 :g11_1_0 :g11_13_0 :g11_14_0 :g11_4_0 :g11_15_0 :g11_16_0 :g11_7_0 :g11_17_0 :g11_18_0 :g11_10_0 :g11_19_0 :g11_c0_0 :g11_c1_0 :g11_c2_0 :g11_c3_0" shape="674.80,307.20 685.20,307.20 685.42,306.09 685.70,305.70 686.09,305.42 686.59,305.26 687.20,305.20 687.20,294.80 686.09,294.58 685.70,294.30 685.42,293.91 685.26,293.41 685.20,292.80 674.80,292.80 674.58,293.91 674.30,294.30 673.91,294.58 673.41,294.74 672.80,294.80 672.80,305.20 673.91,305.42 674.30,305.70 674.58,306.09 674.74,306.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="g12" type="priority" x="680.00" y="380.00" incLanes="g22_g12_0 g22_g12_1 g11_g12_0 g11_g12_1 g02_g12_0 g02_g12_1 :g12_w1_0 :g12_w2_0 :g12_w0_0" intLanes=":g12_0_0 :g12_6_0 :g12_2_0 :g12_3_0 :g12_7_0 :g12_5_0 :g12_c0_0 :g12_c1_0 :g12_c2_0" shape="687.20,385.20 687.20,374.80 686.09,374.58 685.70,374.30 685.42,373.91 685.26,373.41 685.20,372.80 674.80,372.80 674.58,373.91 674.30,374.30 673.91,374.58 673.41,374.74 672.80,374.80 672.80,385.20">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="g20" type="priority" x="760.00" y="220.00" incLanes="g21_g20_0 g21_g20_1 g10_g20_0 g10_g20_1 :g20_w1_0" intLanes=":g20_0_0 :g20_1_0 :g20_c0_0" shape="754.80,225.20 765.20,225.20 764.91,222.02 764.04,219.42 762.60,217.40 760.58,215.96 757.98,215.09 754.80,214.80">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="g21" type="priority" x="760.00" y="300.00" incLanes="g22_g21_0 g22_g21_1 g20_g21_0 g20_g21_1 g11_g21_0 g11_g21_1 :g21_w1_0 :g21_w2_0 :g21_w0_0" intLanes=":g21_6_0 :g21_1_0 :g21_2_0 :g21_7_0 :g21_4_0 :g21_5_0 :g21_c0_0 :g21_c1_0 :g21_c2_0" shape="754.80,307.20 765.20,307.20 765.20,292.80 754.80,292.80 754.58,293.91 754.30,294.30 753.91,294.58 753.41,294.74 752.80,294.80 752.80,305.20 753.91,305.42 754.30,305.70 754.58,306.09 754.74,306.59">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="g22" type="priority" x="760.00" y="380.00" incLanes="g21_g22_0 g21_g22_1 g12_g22_0 g12_g22_1 :g22_w1_0" intLanes=":g22_0_0 :g22_1_0 :g22_c0_0" shape="765.20,374.80 754.80,374.80 754.80,385.20 757.98,384.91 760.58,384.04 762.60,382.60 764.04,380.58 764.91,377.98">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="h0" type="priority" x="520.00" y="300.00" incLanes="g01_h0_0 h7_h0_0 h7_h0_1 h7_h0_2 h1_h0_0 h1_h0_1 h1_h0_2" intLanes=":h0_0_0 :h0_1_0 :h0_1_1 :h0_3_0 :h0_4_0 :h0_4_1 :h0_4_2 :h0_7_0 :h0_7_1 :h0_10_0" shape="532.30,304.45 531.66,295.62 529.74,295.12 528.82,294.34 527.92,293.21 527.06,291.74 526.21,289.91 508.47,297.25 509.17,299.24 509.26,300.00 509.17,300.76 508.91,301.63 508.47,302.75 526.21,310.09 527.07,308.26 527.99,306.79 528.98,305.68 530.02,304.91 531.13,304.50">
        <request index="0" response="0001110000" foes="0001110000" cont="0"/>
        <request index="1" response="1111110000" foes="1111110000" cont="0"/>
        <request index="2" response="1111110000" foes="1111110000" cont="0"/>
        <request index="3" response="0000000000" foes="1000000000" cont="0"/>
        <request index="4" response="0000000000" foes="1000000111" cont="0"/>
        <request index="5" response="0000000000" foes="1000000111" cont="0"/>
        <request index="6" response="0000000000" foes="1000000111" cont="0"/>
        <request index="7" response="0000000000" foes="0000000110" cont="0"/>
        <request index="8" response="0000000000" foes="0000000110" cont="0"/>
        <request index="9" response="0001111000" foes="0001111110" cont="1"/>
    </junction>
    <junction id="h1" type="priority" x="455.60" y="455.60" incLanes="h0_h1_0 h0_h1_1 h0_h1_2 h2_h1_0 h2_h1_1 h2_h1_2" intLanes=":h1_0_0 :h1_1_0 :h1_1_1 :h1_1_2 :h1_4_0 :h1_4_1 :h1_4_2 :h1_7_0" shape="474.15,449.28 473.11,446.25 471.18,446.55 470.66,446.29 470.43,445.75 470.49,444.94 470.86,443.84 453.12,436.50 451.53,440.13 450.00,443.20 448.54,445.70 447.15,447.63 445.82,448.99 444.56,449.78 451.90,467.52 457.22,464.58 460.55,461.38 462.90,458.08 465.28,454.85 468.69,451.86">
        <request index="0" response="00000000" foes="10000000" cont="0"/>
        <request index="1" response="00000000" foes="10000000" cont="0"/>
        <request index="2" response="00000000" foes="10000000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="00000000" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00000000" cont="0"/>
        <request index="7" response="00001111" foes="00001111" cont="0"/>
    </junction>
    <junction id="h2" type="priority" x="300.00" y="520.00" incLanes="h1_h2_0 h1_h2_1 h1_h2_2 h3_h2_0 h3_h2_1 h3_h2_2" intLanes=":h2_0_0 :h2_0_1 :h2_0_2 :h2_3_0 :h2_3_1 :h2_3_2" shape="307.34,527.35 300.00,509.61 292.66,527.35 295.63,528.52 297.97,529.22 300.00,529.46 302.03,529.22 304.37,528.52">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="h3" type="priority" x="144.40" y="455.60" incLanes="h2_h3_0 h2_h3_1 h2_h3_2 h4_h3_0 h4_h3_1 h4_h3_2" intLanes=":h3_0_0 :h3_0_1 :h3_0_2 :h3_3_0 :h3_3_1 :h3_3_2" shape="144.41,465.99 151.75,448.25 134.01,455.59 135.14,457.93 136.52,460.02 138.13,461.87 139.98,463.48 142.07,464.86">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="h4" type="priority" x="80.00" y="300.00" incLanes="h3_h4_0 h3_h4_1 h3_h4_2 h5_h4_0 h5_h4_1 h5_h4_2" intLanes=":h4_0_0 :h4_0_1 :h4_0_2 :h4_3_0 :h4_3_1 :h4_3_2" shape="72.65,307.34 90.39,300.00 72.65,292.66 71.48,295.63 70.78,297.97 70.54,300.00 70.78,302.03 71.48,304.37">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="h5" type="priority" x="144.40" y="144.40" incLanes="h6_h5_0 h6_h5_1 h6_h5_2 h4_h5_0 h4_h5_1 h4_h5_2" intLanes=":h5_0_0 :h5_0_1 :h5_0_2 :h5_3_0 :h5_3_1 :h5_3_2" shape="151.75,151.75 144.41,134.01 142.07,135.14 139.98,136.52 138.13,138.13 136.52,139.98 135.14,142.07 134.01,144.41">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="h6" type="priority" x="300.00" y="80.00" incLanes="h7_h6_0 h7_h6_1 h7_h6_2 h5_h6_0 h5_h6_1 h5_h6_2" intLanes=":h6_0_0 :h6_0_1 :h6_0_2 :h6_3_0 :h6_3_1 :h6_3_2" shape="300.00,90.39 307.34,72.65 304.37,71.48 302.03,70.78 300.00,70.54 297.97,70.78 295.63,71.48 292.66,72.65">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="h7" type="priority" x="455.60" y="144.40" incLanes="h0_h7_0 h0_h7_1 h0_h7_2 g00_h7_0 h6_h7_0 h6_h7_1 h6_h7_2" intLanes=":h7_0_0 :h7_0_1 :h7_0_2 :h7_3_0 :h7_4_0 :h7_4_1 :h7_4_2 :h7_7_0 :h7_7_1 :h7_7_2" shape="453.12,163.50 470.86,156.16 470.43,154.25 470.66,153.71 471.18,153.45 472.00,153.46 473.11,153.75 474.15,150.72 468.69,148.14 465.28,145.15 462.90,141.92 460.55,138.62 457.22,135.42 451.90,132.48 444.56,150.22 447.15,152.37 448.54,154.30 450.00,156.80 451.53,159.87">
        <request index="0" response="0000000000" foes="0001110000" cont="0"/>
        <request index="1" response="0000000000" foes="0001110000" cont="0"/>
        <request index="2" response="0000000000" foes="0001110000" cont="0"/>
        <request index="3" response="1110000000" foes="1110000000" cont="0"/>
        <request index="4" response="1110000111" foes="1110000111" cont="0"/>
        <request index="5" response="1110000111" foes="1110000111" cont="0"/>
        <request index="6" response="1110000111" foes="1110000111" cont="0"/>
        <request index="7" response="0000000000" foes="0001111000" cont="0"/>
        <request index="8" response="0000000000" foes="0001111000" cont="0"/>
        <request index="9" response="0000000000" foes="0001111000" cont="0"/>
    </junction>

    <junction id=":g00_4_0" type="internal" x="602.88" y="223.20" incLanes=":g00_2_0" intLanes=":g00_c0_0 :g00_c1_0"/>
    <junction id=":g00_5_0" type="internal" x="604.46" y="221.29" incLanes=":g00_3_0 g01_g00_1" intLanes=":g00_0_0 :g00_1_0 :g00_c1_0"/>
    <junction id=":g01_12_0" type="internal" x="602.88" y="303.20" incLanes=":g01_3_0" intLanes=":g01_7_0 :g01_11_0 :g01_c0_0 :g01_c1_0"/>
    <junction id=":g01_13_0" type="internal" x="603.13" y="300.92" incLanes=":g01_5_0 h0_g01_0" intLanes=":g01_1_0 :g01_2_0 :g01_7_0 :g01_8_0 :g01_9_0 :g01_10_0 :g01_c1_0 :g01_c2_0"/>
    <junction id=":g01_14_0" type="internal" x="596.69" y="296.80" incLanes=":g01_9_0" intLanes=":g01_1_0 :g01_5_0 :g01_c2_0"/>
    <junction id=":g01_15_0" type="internal" x="597.60" y="299.38" incLanes=":g01_11_0 g11_g01_1" intLanes=":g01_1_0 :g01_2_0 :g01_3_0 :g01_4_0 :g01_7_0 :g01_8_0 :g01_c0_0"/>
    <junction id=":g02_4_0" type="internal" x="597.74" y="376.80" incLanes=":g02_2_0" intLanes=":g02_0_0 :g02_c1_0"/>
    <junction id=":g10_6_0" type="internal" x="682.88" y="223.20" incLanes=":g10_2_0" intLanes=":g10_5_0 :g10_c0_0 :g10_c1_0"/>
    <junction id=":g10_7_0" type="internal" x="676.80" y="219.04" incLanes=":g10_5_0 g20_g10_1" intLanes=":g10_1_0 :g10_2_0 :g10_3_0 :g10_c0_0 :g10_c2_0"/>
    <junction id=":g11_12_0" type="internal" x="676.80" y="302.88" incLanes=":g11_0_0" intLanes=":g11_4_0 :g11_8_0 :g11_c0_0 :g11_c3_0"/>
    <junction id=":g11_13_0" type="internal" x="679.04" y="303.20" incLanes=":g11_2_0 g10_g11_1" intLanes=":g11_4_0 :g11_5_0 :g11_6_0 :g11_7_0 :g11_10_0 :g11_11_0 :g11_c0_0 :g11_c1_0"/>
    <junction id=":g11_14_0" type="internal" x="682.88" y="303.20" incLanes=":g11_3_0" intLanes=":g11_7_0 :g11_11_0 :g11_c0_0 :g11_c1_0"/>
    <junction id=":g11_15_0" type="internal" x="683.20" y="300.96" incLanes=":g11_5_0 g01_g11_1" intLanes=":g11_1_0 :g11_2_0 :g11_7_0 :g11_8_0 :g11_9_0 :g11_10_0 :g11_c1_0 :g11_c2_0"/>
    <junction id=":g11_16_0" type="internal" x="683.20" y="297.12" incLanes=":g11_6_0" intLanes=":g11_2_0 :g11_10_0 :g11_c1_0 :g11_c2_0"/>
    <junction id=":g11_17_0" type="internal" x="680.96" y="296.80" incLanes=":g11_8_0 g12_g11_1" intLanes=":g11_0_0 :g11_1_0 :g11_4_0 :g11_5_0 :g11_10_0 :g11_11_0 :g11_c2_0 :g11_c3_0"/>
    <junction id=":g11_18_0" type="internal" x="677.12" y="296.80" incLanes=":g11_9_0" intLanes=":g11_1_0 :g11_5_0 :g11_c2_0 :g11_c3_0"/>
    <junction id=":g11_19_0" type="internal" x="676.80" y="299.04" incLanes=":g11_11_0 g21_g11_1" intLanes=":g11_1_0 :g11_2_0 :g11_3_0 :g11_4_0 :g11_7_0 :g11_8_0 :g11_c0_0 :g11_c3_0"/>
    <junction id=":g12_6_0" type="internal" x="683.20" y="380.96" incLanes=":g12_1_0 g02_g12_1" intLanes=":g12_3_0 :g12_4_0 :g12_5_0 :g12_c0_0 :g12_c1_0"/>
    <junction id=":g12_7_0" type="internal" x="677.12" y="376.80" incLanes=":g12_4_0" intLanes=":g12_1_0 :g12_c1_0 :g12_c2_0"/>
    <junction id=":g21_6_0" type="internal" x="756.80" y="302.88" incLanes=":g21_0_0" intLanes=":g21_3_0 :g21_c0_0 :g21_c2_0"/>
    <junction id=":g21_7_0" type="internal" x="760.96" y="296.80" incLanes=":g21_3_0 g22_g21_1" intLanes=":g21_0_0 :g21_1_0 :g21_5_0 :g21_c1_0 :g21_c2_0"/>
    <junction id=":h0_10_0" type="internal" x="517.69" y="303.00" incLanes=":h0_9_0 h7_h0_0 h7_h0_1 h7_h0_2" intLanes=":h0_1_0 :h0_1_1 :h0_3_0 :h0_4_0 :h0_4_1 :h0_4_2"/>

    <connection from="g00_g01" to="g01_g11" fromLane="1" toLane="1" via=":g01_6_0" dir="r" state="m"/>
    <connection from="g00_g01" to="g01_g02" fromLane="1" toLane="1" via=":g01_7_0" dir="s" state="m"/>
    <connection from="g00_g01" to="g01_h0" fromLane="1" toLane="0" via=":g01_8_0" dir="l" state="m"/>
    <connection from="g00_g10" to="g10_g20" fromLane="1" toLane="1" via=":g10_4_0" dir="s" state="M"/>
    <connection from="g00_g10" to="g10_g11" fromLane="1" toLane="1" via=":g10_5_0" dir="l" state="m"/>
    <connection from="g00_h7" to="h7_h0" fromLane="0" toLane="0" via=":h7_3_0" dir="r" state="m"/>
    <connection from="g00_h7" to="h7_h6" fromLane="0" toLane="0" via=":h7_4_0" dir="s" state="m"/>
    <connection from="g00_h7" to="h7_h6" fromLane="0" toLane="1" via=":h7_4_1" dir="s" state="m"/>
    <connection from="g00_h7" to="h7_h6" fromLane="0" toLane="2" via=":h7_4_2" dir="s" state="m"/>
    <connection from="g01_g00" to="g00_h7" fromLane="1" toLane="0" via=":g00_0_0" dir="r" state="M"/>
    <connection from="g01_g00" to="g00_g10" fromLane="1" toLane="1" via=":g00_1_0" dir="l" state="m"/>
    <connection from="g01_g02" to="g02_g12" fromLane="1" toLane="1" via=":g02_1_0" dir="r" state="m"/>
    <connection from="g01_g11" to="g11_g10" fromLane="1" toLane="1" via=":g11_9_0" tl="g11" linkIndex="9" dir="r" state="o"/>
    <connection from="g01_g11" to="g11_g21" fromLane="1" toLane="1" via=":g11_10_0" tl="g11" linkIndex="10" dir="s" state="o"/>
    <connection from="g01_g11" to="g11_g12" fromLane="1" toLane="1" via=":g11_11_0" tl="g11" linkIndex="11" dir="l" state="o"/>
    <connection from="g01_h0" to="h0_h1" fromLane="0" toLane="0" via=":h0_0_0" dir="r" state="m"/>
    <connection from="g01_h0" to="h0_h7" fromLane="0" toLane="1" via=":h0_1_0" dir="l" state="m"/>
    <connection from="g01_h0" to="h0_h7" fromLane="0" toLane="2" via=":h0_1_1" dir="l" state="m"/>
    <connection from="g02_g01" to="g01_h0" fromLane="1" toLane="0" via=":g01_0_0" dir="r" state="m"/>
    <connection from="g02_g01" to="g01_g00" fromLane="1" toLane="1" via=":g01_1_0" dir="s" state="m"/>
    <connection from="g02_g01" to="g01_g11" fromLane="1" toLane="1" via=":g01_2_0" dir="l" state="m"/>
    <connection from="g02_g12" to="g12_g11" fromLane="1" toLane="1" via=":g12_4_0" dir="r" state="m"/>
    <connection from="g02_g12" to="g12_g22" fromLane="1" toLane="1" via=":g12_5_0" dir="s" state="M"/>
    <connection from="g10_g00" to="g00_g01" fromLane="1" toLane="1" via=":g00_2_0" dir="r" state="m"/>
    <connection from="g10_g00" to="g00_h7" fromLane="1" toLane="0" via=":g00_3_0" dir="l" state="m"/>
    <connection from="g10_g11" to="g11_g21" fromLane="1" toLane="1" via=":g11_6_0" tl="g11" linkIndex="6" dir="r" state="o"/>
    <connection from="g10_g11" to="g11_g12" fromLane="1" toLane="1" via=":g11_7_0" tl="g11" linkIndex="7" dir="s" state="o"/>
    <connection from="g10_g11" to="g11_g01" fromLane="1" toLane="1" via=":g11_8_0" tl="g11" linkIndex="8" dir="l" state="o"/>
    <connection from="g10_g20" to="g20_g21" fromLane="1" toLane="1" via=":g20_1_0" dir="l" state="m"/>
    <connection from="g11_g01" to="g01_g02" fromLane="1" toLane="1" via=":g01_3_0" dir="r" state="m"/>
    <connection from="g11_g01" to="g01_h0" fromLane="1" toLane="0" via=":g01_4_0" dir="s" state="M"/>
    <connection from="g11_g01" to="g01_g00" fromLane="1" toLane="1" via=":g01_5_0" dir="l" state="m"/>
    <connection from="g11_g10" to="g10_g00" fromLane="1" toLane="1" via=":g10_0_0" dir="r" state="m"/>
    <connection from="g11_g10" to="g10_g20" fromLane="1" toLane="1" via=":g10_1_0" dir="l" state="m"/>
    <connection from="g11_g12" to="g12_g22" fromLane="1" toLane="1" via=":g12_2_0" dir="r" state="m"/>
    <connection from="g11_g12" to="g12_g02" fromLane="1" toLane="1" via=":g12_3_0" dir="l" state="m"/>
    <connection from="g11_g21" to="g21_g20" fromLane="1" toLane="1" via=":g21_4_0" dir="r" state="m"/>
    <connection from="g11_g21" to="g21_g22" fromLane="1" toLane="1" via=":g21_5_0" dir="l" state="m"/>
    <connection from="g12_g02" to="g02_g01" fromLane="1" toLane="1" via=":g02_0_0" dir="l" state="m"/>
    <connection from="g12_g11" to="g11_g01" fromLane="1" toLane="1" via=":g11_0_0" tl="g11" linkIndex="0" dir="r" state="o"/>
    <connection from="g12_g11" to="g11_g10" fromLane="1" toLane="1" via=":g11_1_0" tl="g11" linkIndex="1" dir="s" state="o"/>
    <connection from="g12_g11" to="g11_g21" fromLane="1" toLane="1" via=":g11_2_0" tl="g11" linkIndex="2" dir="l" state="o"/>
    <connection from="g12_g22" to="g22_g21" fromLane="1" toLane="1" via=":g22_1_0" dir="r" state="m"/>
    <connection from="g20_g10" to="g10_g11" fromLane="1" toLane="1" via=":g10_2_0" dir="r" state="m"/>
    <connection from="g20_g10" to="g10_g00" fromLane="1" toLane="1" via=":g10_3_0" dir="s" state="M"/>
    <connection from="g20_g21" to="g21_g22" fromLane="1" toLane="1" via=":g21_2_0" dir="s" state="M"/>
    <connection from="g20_g21" to="g21_g11" fromLane="1" toLane="1" via=":g21_3_0" dir="l" state="m"/>
    <connection from="g21_g11" to="g11_g12" fromLane="1" toLane="1" via=":g11_3_0" tl="g11" linkIndex="3" dir="r" state="o"/>
    <connection from="g21_g11" to="g11_g01" fromLane="1" toLane="1" via=":g11_4_0" tl="g11" linkIndex="4" dir="s" state="o"/>
    <connection from="g21_g11" to="g11_g10" fromLane="1" toLane="1" via=":g11_5_0" tl="g11" linkIndex="5" dir="l" state="o"/>
    <connection from="g21_g20" to="g20_g10" fromLane="1" toLane="1" via=":g20_0_0" dir="r" state="M"/>
    <connection from="g21_g22" to="g22_g12" fromLane="1" toLane="1" via=":g22_0_0" dir="l" state="M"/>
    <connection from="g22_g12" to="g12_g02" fromLane="1" toLane="1" via=":g12_0_0" dir="s" state="M"/>
    <connection from="g22_g12" to="g12_g11" fromLane="1" toLane="1" via=":g12_1_0" dir="l" state="m"/>
    <connection from="g22_g21" to="g21_g11" fromLane="1" toLane="1" via=":g21_0_0" dir="r" state="m"/>
    <connection from="g22_g21" to="g21_g20" fromLane="1" toLane="1" via=":g21_1_0" dir="s" state="M"/>
    <connection from="h0_g01" to="g01_g00" fromLane="0" toLane="1" via=":g01_9_0" dir="r" state="m"/>
    <connection from="h0_g01" to="g01_g11" fromLane="0" toLane="1" via=":g01_10_0" dir="s" state="M"/>
    <connection from="h0_g01" to="g01_g02" fromLane="0" toLane="1" via=":g01_11_0" dir="l" state="m"/>
    <connection from="h0_h1" to="h1_g02" fromLane="0" toLane="0" via=":h1_0_0" dir="r" state="M"/>
    <connection from="h0_h1" to="h1_h2" fromLane="0" toLane="0" via=":h1_1_0" dir="l" state="M"/>
    <connection from="h0_h1" to="h1_h2" fromLane="1" toLane="1" via=":h1_1_1" dir="l" state="M"/>
    <connection from="h0_h1" to="h1_h2" fromLane="2" toLane="2" via=":h1_1_2" dir="l" state="M"/>
    <connection from="h0_h7" to="h7_h6" fromLane="0" toLane="0" via=":h7_0_0" dir="r" state="M"/>
    <connection from="h0_h7" to="h7_h6" fromLane="1" toLane="1" via=":h7_0_1" dir="r" state="M"/>
    <connection from="h0_h7" to="h7_h6" fromLane="2" toLane="2" via=":h7_0_2" dir="r" state="M"/>
    <connection from="h1_g02" to="g02_g01" fromLane="0" toLane="1" via=":g02_2_0" dir="r" state="m"/>
    <connection from="h1_g02" to="g02_g12" fromLane="0" toLane="1" via=":g02_3_0" dir="l" state="m"/>
    <connection from="h1_h0" to="h0_h7" fromLane="0" toLane="0" via=":h0_7_0" dir="r" state="M"/>
    <connection from="h1_h0" to="h0_h7" fromLane="1" toLane="1" via=":h0_7_1" dir="r" state="M"/>
    <connection from="h1_h0" to="h0_g01" fromLane="2" toLane="0" via=":h0_9_0" dir="l" state="m"/>
    <connection from="h1_h2" to="h2_h3" fromLane="0" toLane="0" via=":h2_0_0" dir="l" state="M"/>
    <connection from="h1_h2" to="h2_h3" fromLane="1" toLane="1" via=":h2_0_1" dir="l" state="M"/>
    <connection from="h1_h2" to="h2_h3" fromLane="2" toLane="2" via=":h2_0_2" dir="l" state="M"/>
    <connection from="h2_h1" to="h1_h0" fromLane="0" toLane="0" via=":h1_4_0" dir="r" state="M"/>
    <connection from="h2_h1" to="h1_h0" fromLane="1" toLane="1" via=":h1_4_1" dir="r" state="M"/>
    <connection from="h2_h1" to="h1_h0" fromLane="1" toLane="2" via=":h1_4_2" dir="r" state="M"/>
    <connection from="h2_h1" to="h1_g02" fromLane="2" toLane="0" via=":h1_7_0" dir="s" state="m"/>
    <connection from="h2_h3" to="h3_h4" fromLane="0" toLane="0" via=":h3_0_0" dir="l" state="M"/>
    <connection from="h2_h3" to="h3_h4" fromLane="1" toLane="1" via=":h3_0_1" dir="l" state="M"/>
    <connection from="h2_h3" to="h3_h4" fromLane="2" toLane="2" via=":h3_0_2" dir="l" state="M"/>
    <connection from="h3_h2" to="h2_h1" fromLane="0" toLane="0" via=":h2_3_0" dir="r" state="M"/>
    <connection from="h3_h2" to="h2_h1" fromLane="1" toLane="1" via=":h2_3_1" dir="r" state="M"/>
    <connection from="h3_h2" to="h2_h1" fromLane="2" toLane="2" via=":h2_3_2" dir="r" state="M"/>
    <connection from="h3_h4" to="h4_h5" fromLane="0" toLane="0" via=":h4_0_0" dir="l" state="M"/>
    <connection from="h3_h4" to="h4_h5" fromLane="1" toLane="1" via=":h4_0_1" dir="l" state="M"/>
    <connection from="h3_h4" to="h4_h5" fromLane="2" toLane="2" via=":h4_0_2" dir="l" state="M"/>
    <connection from="h4_h3" to="h3_h2" fromLane="0" toLane="0" via=":h3_3_0" dir="r" state="M"/>
    <connection from="h4_h3" to="h3_h2" fromLane="1" toLane="1" via=":h3_3_1" dir="r" state="M"/>
    <connection from="h4_h3" to="h3_h2" fromLane="2" toLane="2" via=":h3_3_2" dir="r" state="M"/>
    <connection from="h4_h5" to="h5_h6" fromLane="0" toLane="0" via=":h5_3_0" dir="l" state="M"/>
    <connection from="h4_h5" to="h5_h6" fromLane="1" toLane="1" via=":h5_3_1" dir="l" state="M"/>
    <connection from="h4_h5" to="h5_h6" fromLane="2" toLane="2" via=":h5_3_2" dir="l" state="M"/>
    <connection from="h5_h4" to="h4_h3" fromLane="0" toLane="0" via=":h4_3_0" dir="r" state="M"/>
    <connection from="h5_h4" to="h4_h3" fromLane="1" toLane="1" via=":h4_3_1" dir="r" state="M"/>
    <connection from="h5_h4" to="h4_h3" fromLane="2" toLane="2" via=":h4_3_2" dir="r" state="M"/>
    <connection from="h5_h6" to="h6_h7" fromLane="0" toLane="0" via=":h6_3_0" dir="l" state="M"/>
    <connection from="h5_h6" to="h6_h7" fromLane="1" toLane="1" via=":h6_3_1" dir="l" state="M"/>
    <connection from="h5_h6" to="h6_h7" fromLane="2" toLane="2" via=":h6_3_2" dir="l" state="M"/>
    <connection from="h6_h5" to="h5_h4" fromLane="0" toLane="0" via=":h5_0_0" dir="r" state="M"/>
    <connection from="h6_h5" to="h5_h4" fromLane="1" toLane="1" via=":h5_0_1" dir="r" state="M"/>
    <connection from="h6_h5" to="h5_h4" fromLane="2" toLane="2" via=":h5_0_2" dir="r" state="M"/>
    <connection from="h6_h7" to="h7_h0" fromLane="0" toLane="0" via=":h7_7_0" dir="l" state="M"/>
    <connection from="h6_h7" to="h7_h0" fromLane="1" toLane="1" via=":h7_7_1" dir="l" state="M"/>
    <connection from="h6_h7" to="h7_h0" fromLane="2" toLane="2" via=":h7_7_2" dir="l" state="M"/>
    <connection from="h7_h0" to="h0_g01" fromLane="0" toLane="0" via=":h0_3_0" dir="r" state="M"/>
    <connection from="h7_h0" to="h0_h1" fromLane="0" toLane="0" via=":h0_4_0" dir="l" state="M"/>
    <connection from="h7_h0" to="h0_h1" fromLane="1" toLane="1" via=":h0_4_1" dir="l" state="M"/>
    <connection from="h7_h0" to="h0_h1" fromLane="2" toLane="2" via=":h0_4_2" dir="l" state="M"/>
    <connection from="h7_h6" to="h6_h5" fromLane="0" toLane="0" via=":h6_0_0" dir="r" state="M"/>
    <connection from="h7_h6" to="h6_h5" fromLane="1" toLane="1" via=":h6_0_1" dir="r" state="M"/>
    <connection from="h7_h6" to="h6_h5" fromLane="2" toLane="2" via=":h6_0_2" dir="r" state="M"/>

    <connection from=":g00_0" to="g00_h7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g00_1" to="g00_g10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g00_2" to="g00_g01" fromLane="0" toLane="1" via=":g00_4_0" dir="r" state="m"/>
    <connection from=":g00_4" to="g00_g01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g00_3" to="g00_h7" fromLane="0" toLane="0" via=":g00_5_0" dir="l" state="m"/>
    <connection from=":g00_5" to="g00_h7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g01_0" to="g01_h0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":g01_1" to="g01_g00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g01_2" to="g01_g11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g01_3" to="g01_g02" fromLane="0" toLane="1" via=":g01_12_0" dir="r" state="m"/>
    <connection from=":g01_12" to="g01_g02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g01_4" to="g01_h0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_5" to="g01_g00" fromLane="0" toLane="1" via=":g01_13_0" dir="l" state="m"/>
    <connection from=":g01_13" to="g01_g00" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":g01_6" to="g01_g11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":g01_7" to="g01_g02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g01_8" to="g01_h0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g01_9" to="g01_g00" fromLane="0" toLane="1" via=":g01_14_0" dir="r" state="m"/>
    <connection from=":g01_14" to="g01_g00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g01_10" to="g01_g11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g01_11" to="g01_g02" fromLane="0" toLane="1" via=":g01_15_0" dir="l" state="m"/>
    <connection from=":g01_15" to="g01_g02" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":g02_0" to="g02_g01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g02_1" to="g02_g12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":g02_2" to="g02_g01" fromLane="0" toLane="1" via=":g02_4_0" dir="r" state="m"/>
    <connection from=":g02_4" to="g02_g01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g02_3" to="g02_g12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g10_0" to="g10_g00" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":g10_1" to="g10_g20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g10_2" to="g10_g11" fromLane="0" toLane="1" via=":g10_6_0" dir="r" state="m"/>
    <connection from=":g10_6" to="g10_g11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g10_3" to="g10_g00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g10_4" to="g10_g20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g10_5" to="g10_g11" fromLane="0" toLane="1" via=":g10_7_0" dir="l" state="m"/>
    <connection from=":g10_7" to="g10_g11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":g11_0" to="g11_g01" fromLane="0" toLane="1" via=":g11_12_0" dir="r" state="m"/>
    <connection from=":g11_12" to="g11_g01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g11_1" to="g11_g10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g11_2" to="g11_g21" fromLane="0" toLane="1" via=":g11_13_0" dir="l" state="m"/>
    <connection from=":g11_13" to="g11_g21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":g11_3" to="g11_g12" fromLane="0" toLane="1" via=":g11_14_0" dir="r" state="m"/>
    <connection from=":g11_14" to="g11_g12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g11_4" to="g11_g01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g11_5" to="g11_g10" fromLane="0" toLane="1" via=":g11_15_0" dir="l" state="m"/>
    <connection from=":g11_15" to="g11_g10" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":g11_6" to="g11_g21" fromLane="0" toLane="1" via=":g11_16_0" dir="r" state="m"/>
    <connection from=":g11_16" to="g11_g21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g11_7" to="g11_g12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g11_8" to="g11_g01" fromLane="0" toLane="1" via=":g11_17_0" dir="l" state="m"/>
    <connection from=":g11_17" to="g11_g01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":g11_9" to="g11_g10" fromLane="0" toLane="1" via=":g11_18_0" dir="r" state="m"/>
    <connection from=":g11_18" to="g11_g10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g11_10" to="g11_g21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g11_11" to="g11_g12" fromLane="0" toLane="1" via=":g11_19_0" dir="l" state="m"/>
    <connection from=":g11_19" to="g11_g12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":g12_0" to="g12_g02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g12_1" to="g12_g11" fromLane="0" toLane="1" via=":g12_6_0" dir="l" state="m"/>
    <connection from=":g12_6" to="g12_g11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":g12_2" to="g12_g22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":g12_3" to="g12_g02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g12_4" to="g12_g11" fromLane="0" toLane="1" via=":g12_7_0" dir="r" state="m"/>
    <connection from=":g12_7" to="g12_g11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g12_5" to="g12_g22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g20_0" to="g20_g10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":g20_1" to="g20_g21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g21_0" to="g21_g11" fromLane="0" toLane="1" via=":g21_6_0" dir="r" state="m"/>
    <connection from=":g21_6" to="g21_g11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g21_1" to="g21_g20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g21_2" to="g21_g22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g21_3" to="g21_g11" fromLane="0" toLane="1" via=":g21_7_0" dir="l" state="m"/>
    <connection from=":g21_7" to="g21_g11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":g21_4" to="g21_g20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":g21_5" to="g21_g22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g22_0" to="g22_g12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g22_1" to="g22_g21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":h0_0" to="h0_h1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h0_1" to="h0_h7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":h0_1" to="h0_h7" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":h0_3" to="h0_g01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h0_4" to="h0_h1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h0_4" to="h0_h1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":h0_4" to="h0_h1" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":h0_7" to="h0_h7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h0_7" to="h0_h7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":h0_9" to="h0_g01" fromLane="0" toLane="0" via=":h0_10_0" dir="l" state="m"/>
    <connection from=":h0_10" to="h0_g01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h1_0" to="h1_g02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h1_1" to="h1_h2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h1_1" to="h1_h2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":h1_1" to="h1_h2" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":h1_4" to="h1_h0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h1_4" to="h1_h0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":h1_4" to="h1_h0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":h1_7" to="h1_g02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2_0" to="h2_h3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h2_0" to="h2_h3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":h2_0" to="h2_h3" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":h2_3" to="h2_h1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h2_3" to="h2_h1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":h2_3" to="h2_h1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":h3_0" to="h3_h4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h3_0" to="h3_h4" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":h3_0" to="h3_h4" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":h3_3" to="h3_h2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h3_3" to="h3_h2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":h3_3" to="h3_h2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":h4_0" to="h4_h5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h4_0" to="h4_h5" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":h4_0" to="h4_h5" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":h4_3" to="h4_h3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h4_3" to="h4_h3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":h4_3" to="h4_h3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":h5_0" to="h5_h4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h5_0" to="h5_h4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":h5_0" to="h5_h4" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":h5_3" to="h5_h6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h5_3" to="h5_h6" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":h5_3" to="h5_h6" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":h6_0" to="h6_h5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h6_0" to="h6_h5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":h6_0" to="h6_h5" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":h6_3" to="h6_h7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h6_3" to="h6_h7" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":h6_3" to="h6_h7" fromLane="2" toLane="2" dir="l" state="M"/>
    <connection from=":h7_0" to="h7_h6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h7_0" to="h7_h6" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":h7_0" to="h7_h6" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":h7_3" to="h7_h0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h7_4" to="h7_h6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h7_4" to="h7_h6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h7_4" to="h7_h6" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":h7_7" to="h7_h0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":h7_7" to="h7_h0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":h7_7" to="h7_h0" fromLane="2" toLane="2" dir="l" state="M"/>

    <connection from=":g00_c0" to=":g00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g00_c1" to=":g00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g01_g00" to=":g00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g00_w1" to=":g00_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g00_w1" to="g00_g01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g10_g00" to=":g00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g00_w2" to=":g00_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g00_w2" to="g00_g10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_c0" to=":g01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_c1" to=":g01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_c2" to=":g01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g02_g01" to=":g01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_w1" to=":g01_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g01_w1" to="g01_g02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g11_g01" to=":g01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_w2" to=":g01_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g01_w2" to="g01_g11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g00_g01" to=":g01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_w3" to=":g01_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g01_w3" to="g01_g00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02_c0" to=":g02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02_c1" to=":g02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g12_g02" to=":g02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02_w1" to=":g02_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g02_w1" to="g02_g12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g01_g02" to=":g02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02_w2" to=":g02_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g02_w2" to="g02_g01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_c0" to=":g10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_c1" to=":g10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_c2" to=":g10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_w0" to=":g10_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g10_w0" to="g10_g00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g11_g10" to=":g10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_w1" to=":g10_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g10_w1" to="g10_g11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g20_g10" to=":g10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g10_w2" to=":g10_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g10_w2" to="g10_g20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g00_g10" to=":g10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_c0" to=":g11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_c1" to=":g11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_c2" to=":g11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_c3" to=":g11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_w0" to=":g11_c3" fromLane="0" toLane="0" tl="g11" linkIndex="15" dir="s" state="M"/>
    <connection from=":g11_w0" to="g11_g01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g12_g11" to=":g11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_w1" to=":g11_c0" fromLane="0" toLane="0" tl="g11" linkIndex="12" dir="s" state="M"/>
    <connection from=":g11_w1" to="g11_g12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g21_g11" to=":g11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_w2" to=":g11_c1" fromLane="0" toLane="0" tl="g11" linkIndex="13" dir="s" state="M"/>
    <connection from=":g11_w2" to="g11_g21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g10_g11" to=":g11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g11_w3" to=":g11_c2" fromLane="0" toLane="0" tl="g11" linkIndex="14" dir="s" state="M"/>
    <connection from=":g11_w3" to="g11_g10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g01_g11" to=":g11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_c0" to=":g12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_c1" to=":g12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_c2" to=":g12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_w0" to=":g12_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g12_w0" to="g12_g02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g22_g12" to=":g12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_w1" to=":g12_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g12_w1" to="g12_g22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g11_g12" to=":g12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g12_w2" to=":g12_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g12_w2" to="g12_g11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g02_g12" to=":g12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_c0" to=":g20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_w0" to="g20_g10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g21_g20" to=":g20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_w1" to=":g20_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g20_w1" to="g20_g21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g10_g20" to=":g20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_c0" to=":g21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_c1" to=":g21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_c2" to=":g21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_w0" to=":g21_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g21_w0" to="g21_g11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g22_g21" to=":g21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_w1" to=":g21_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g21_w1" to="g21_g22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g20_g21" to=":g21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g21_w2" to=":g21_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g21_w2" to="g21_g20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g11_g21" to=":g21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_c0" to=":g22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_w0" to="g22_g12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g21_g22" to=":g22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_w1" to=":g22_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g22_w1" to="g22_g21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g12_g22" to=":g22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
