<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="81.15,81.15,760.00,518.85" origBoundary="81.15,81.15,760.00,518.85" projParameter="!"/>

    <edge id=":g00_0" function="internal">
        <lane id=":g00_0_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="28.29" width="3.50" shape="598.25,234.50 597.54,227.76 595.41,221.33 591.86,215.20 586.90,209.37"/>
    </edge>
    <edge id=":g00_1" function="internal">
        <lane id=":g00_1_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="598.25,234.50 599.27,227.39 602.31,222.31 607.39,219.27 614.50,218.25"/>
    </edge>
    <edge id=":g00_2" function="internal">
        <lane id=":g00_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="614.50,221.75 608.92,222.55 604.94,224.94 602.55,228.92 602.32,230.50"/>
    </edge>
    <edge id=":g00_3" function="internal">
        <lane id=":g00_3_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="3.46" width="3.50" shape="614.50,221.75 611.06,221.39"/>
    </edge>
    <edge id=":g00_4" function="internal">
        <lane id=":g00_4_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="602.32,230.50 601.75,234.50"/>
    </edge>
    <edge id=":g00_5" function="internal">
        <lane id=":g00_5_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="27.57" width="3.50" shape="611.06,221.39 607.07,220.98 599.99,218.66 593.26,214.79 586.90,209.37"/>
    </edge>
    <edge id=":g00_c0" function="crossing" crossingEdges="g00_g01 g01_g00">
        <lane id=":g00_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="603.50,232.50 596.50,232.50" outlineShape="603.50,234.50 596.50,234.50 596.22,230.50 604.02,230.50 603.81,231.14"/>
    </edge>
    <edge id=":g00_c1" function="crossing" crossingEdges="g00_g10 g10_g00">
        <lane id=":g00_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="612.50,216.50 612.50,223.50" outlineShape="614.50,216.40 614.50,223.60 611.14,223.81 610.50,224.02 610.50,216.34"/>
    </edge>
    <edge id=":g00_w0" function="walkingarea">
        <lane id=":g00_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="594.50,234.50 596.50,234.50 596.20,230.21 595.30,226.05 593.79,222.00 591.68,218.08 588.97,214.29"/>
    </edge>
    <edge id=":g00_w1" function="walkingarea">
        <lane id=":g00_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="603.50,234.50 605.50,234.50 614.50,225.50 614.50,223.50 611.14,223.81 608.39,224.72 606.25,226.25 604.72,228.39 603.81,231.14"/>
    </edge>
    <edge id=":g00_w2" function="walkingarea">
        <lane id=":g00_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="614.50,216.50 614.50,214.50 591.19,210.69 594.78,212.78 598.91,214.41 603.57,215.57 608.77,216.27"/>
    </edge>
    <edge id=":g01_0" function="internal">
        <lane id=":g01_0_0" index="0" disallow="pedestrian bicycle" speed="9.10" length="19.96" width="3.50" shape="598.25,314.50 597.45,309.08 595.04,305.40 591.03,303.44 585.42,303.22"/>
    </edge>
    <edge id=":g01_1" function="internal">
        <lane id=":g01_1_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="598.25,314.50 598.25,285.50"/>
    </edge>
    <edge id=":g01_2" function="internal">
        <lane id=":g01_2_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="598.25,314.50 599.27,307.39 602.31,302.31 607.39,299.27 614.50,298.25"/>
    </edge>
    <edge id=":g01_3" function="internal">
        <lane id=":g01_3_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="614.50,301.75 608.92,302.55 604.94,304.94 602.55,308.92 602.32,310.50"/>
    </edge>
    <edge id=":g01_4" function="internal">
        <lane id=":g01_4_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="29.12" width="3.50" shape="614.50,301.75 606.44,301.91 598.08,302.30 590.66,302.78 585.42,303.22"/>
    </edge>
    <edge id=":g01_5" function="internal">
        <lane id=":g01_5_0" index="0" disallow="pedestrian" speed="8.33" length="7.02" width="3.50" shape="614.50,301.75 607.55,300.76"/>
    </edge>
    <edge id=":g01_12" function="internal">
        <lane id=":g01_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="602.32,310.50 601.75,314.50"/>
    </edge>
    <edge id=":g01_13" function="internal">
        <lane id=":g01_13_0" index="0" disallow="pedestrian" speed="8.33" length="19.19" width="3.50" shape="607.55,300.76 607.39,300.73 602.31,297.69 599.27,292.61 598.25,285.50"/>
    </edge>
    <edge id=":g01_6" function="internal">
        <lane id=":g01_6_0" index="0" disallow="pedestrian" speed="8.33" length="20.56" width="3.50" shape="601.75,285.50 602.55,291.08 604.94,295.06 608.92,297.45 614.50,298.25"/>
    </edge>
    <edge id=":g01_7" function="internal">
        <lane id=":g01_7_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="601.75,285.50 601.75,314.50"/>
    </edge>
    <edge id=":g01_8" function="internal">
        <lane id=":g01_8_0" index="0" disallow="pedestrian bicycle" speed="11.28" length="26.91" width="3.50" shape="601.75,285.50 600.73,292.64 597.67,297.97 592.57,301.50 585.42,303.22"/>
    </edge>
    <edge id=":g01_9" function="internal">
        <lane id=":g01_9_0" index="0" disallow="pedestrian bicycle" speed="9.17" length="16.27" width="3.50" shape="584.97,296.74 590.78,296.53 594.93,294.59 597.42,290.91 597.64,289.50"/>
    </edge>
    <edge id=":g01_10" function="internal">
        <lane id=":g01_10_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="29.58" width="3.50" shape="584.97,296.74 590.27,297.18 597.85,297.68 606.37,298.08 614.50,298.25"/>
    </edge>
    <edge id=":g01_11" function="internal">
        <lane id=":g01_11_0" index="0" disallow="pedestrian bicycle" speed="11.35" length="10.03" width="3.50" shape="584.97,296.74 592.31,298.48 594.37,299.87"/>
    </edge>
    <edge id=":g01_14" function="internal">
        <lane id=":g01_14_0" index="0" disallow="pedestrian bicycle" speed="9.17" length="4.05" width="3.50" shape="597.64,289.50 598.25,285.50"/>
    </edge>
    <edge id=":g01_15" function="internal">
        <lane id=":g01_15_0" index="0" disallow="pedestrian bicycle" speed="11.35" length="17.26" width="3.50" shape="594.37,299.87 597.55,302.02 600.70,307.36 601.75,314.50"/>
    </edge>
    <edge id=":g01_c0" function="crossing" crossingEdges="g01_g02 g02_g01">
        <lane id=":g01_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="603.50,312.50 596.50,312.50" outlineShape="603.50,314.50 596.50,314.50 596.20,311.28 595.92,310.50 604.02,310.50 603.81,311.14"/>
    </edge>
    <edge id=":g01_c1" function="crossing" crossingEdges="g01_g11 g11_g01">
        <lane id=":g01_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="612.50,296.50 612.50,303.50" outlineShape="614.50,296.50 614.50,303.50 611.14,303.81 610.50,304.02 610.50,295.98 611.14,296.19"/>
    </edge>
    <edge id=":g01_c2" function="crossing" crossingEdges="g01_g00 g00_g01">
        <lane id=":g01_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="596.50,287.50 603.50,287.50" outlineShape="596.50,285.50 603.50,285.50 603.81,288.86 604.02,289.50 595.90,289.50 596.18,288.72"/>
    </edge>
    <edge id=":g01_w0" function="walkingarea">
        <lane id=":g01_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="594.50,314.50 596.50,314.50 596.20,311.28 595.29,308.71 593.77,306.80 591.65,305.53 588.93,304.92"/>
    </edge>
    <edge id=":g01_w1" function="walkingarea">
        <lane id=":g01_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="603.50,314.50 605.50,314.50 614.50,305.50 614.50,303.50 611.14,303.81 608.39,304.72 606.25,306.25 604.72,308.39 603.81,311.14"/>
    </edge>
    <edge id=":g01_w2" function="walkingarea">
        <lane id=":g01_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="614.50,296.50 614.50,294.50 605.50,285.50 603.50,285.50 603.81,288.86 604.72,291.61 606.25,293.75 608.39,295.28 611.14,296.19"/>
    </edge>
    <edge id=":g01_w3" function="walkingarea">
        <lane id=":g01_w3_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="596.50,285.50 594.50,285.50 588.61,295.05 591.45,294.45 593.66,293.19 595.24,291.28 596.18,288.72"/>
    </edge>
    <edge id=":g02_0" function="internal">
        <lane id=":g02_0_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="614.50,381.75 607.39,380.73 602.31,377.69 599.27,372.61 598.25,365.50"/>
    </edge>
    <edge id=":g02_1" function="internal">
        <lane id=":g02_1_0" index="0" disallow="pedestrian" speed="8.33" length="20.56" width="3.50" shape="601.75,365.50 602.55,371.08 604.94,375.06 608.92,377.45 614.50,378.25"/>
    </edge>
    <edge id=":g02_2" function="internal">
        <lane id=":g02_2_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="24.27" width="3.50" shape="586.90,390.63 591.86,384.80 595.41,378.67 597.54,372.24 597.83,369.50"/>
    </edge>
    <edge id=":g02_3" function="internal">
        <lane id=":g02_3_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="31.04" width="3.50" shape="586.90,390.63 593.26,385.21 599.99,381.34 607.07,379.02 614.50,378.25"/>
    </edge>
    <edge id=":g02_4" function="internal">
        <lane id=":g02_4_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="4.02" width="3.50" shape="597.83,369.50 598.25,365.50"/>
    </edge>
    <edge id=":g02_c0" function="crossing" crossingEdges="g02_g12 g12_g02">
        <lane id=":g02_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="612.50,376.50 612.50,383.50" outlineShape="614.50,376.50 614.50,383.50 610.50,383.66 610.50,375.98 611.14,376.19"/>
    </edge>
    <edge id=":g02_c1" function="crossing" crossingEdges="g02_g01 g01_g02">
        <lane id=":g02_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="596.50,367.50 603.50,367.50" outlineShape="596.50,365.50 603.50,365.50 603.81,368.86 604.02,369.50 596.22,369.50"/>
    </edge>
    <edge id=":g02_w0" function="walkingarea">
        <lane id=":g02_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="614.50,385.50 614.50,383.50 608.77,383.73 603.57,384.43 598.91,385.59 594.78,387.22 591.19,389.31"/>
    </edge>
    <edge id=":g02_w1" function="walkingarea">
        <lane id=":g02_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="614.50,376.50 614.50,374.50 605.50,365.50 603.50,365.50 603.81,368.86 604.72,371.61 606.25,373.75 608.39,375.28 611.14,376.19"/>
    </edge>
    <edge id=":g02_w2" function="walkingarea">
        <lane id=":g02_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="596.50,365.50 594.50,365.50 588.97,385.71 591.68,381.92 593.79,378.00 595.30,373.95 596.20,369.79"/>
    </edge>
    <edge id=":g10_0" function="internal">
        <lane id=":g10_0_0" index="0" disallow="pedestrian" speed="8.33" length="20.56" width="3.50" shape="678.25,234.50 677.45,228.92 675.06,224.94 671.08,222.55 665.50,221.75"/>
    </edge>
    <edge id=":g10_1" function="internal">
        <lane id=":g10_1_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="678.25,234.50 679.27,227.39 682.31,222.31 687.39,219.27 694.50,218.25"/>
    </edge>
    <edge id=":g10_2" function="internal">
        <lane id=":g10_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="694.50,221.75 688.92,222.55 684.94,224.94 682.55,228.92 682.32,230.50"/>
    </edge>
    <edge id=":g10_3" function="internal">
        <lane id=":g10_3_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="694.50,221.75 665.50,221.75"/>
    </edge>
    <edge id=":g10_6" function="internal">
        <lane id=":g10_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="682.32,230.50 681.75,234.50"/>
    </edge>
    <edge id=":g10_4" function="internal">
        <lane id=":g10_4_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="665.50,218.25 694.50,218.25"/>
    </edge>
    <edge id=":g10_5" function="internal">
        <lane id=":g10_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="665.50,218.25 671.51,219.11"/>
    </edge>
    <edge id=":g10_7" function="internal">
        <lane id=":g10_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="671.51,219.11 672.61,219.27 677.69,222.31 680.73,227.39 681.75,234.50"/>
    </edge>
    <edge id=":g10_c0" function="crossing" crossingEdges="g10_g11 g11_g10">
        <lane id=":g10_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="683.50,232.50 676.50,232.50" outlineShape="683.50,234.50 676.50,234.50 676.19,231.14 675.98,230.50 684.02,230.50 683.81,231.14"/>
    </edge>
    <edge id=":g10_c1" function="crossing" crossingEdges="g10_g20 g20_g10">
        <lane id=":g10_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="692.50,216.50 692.50,223.50" outlineShape="694.50,216.40 694.50,223.60 691.14,223.81 690.50,224.02 690.50,216.50"/>
    </edge>
    <edge id=":g10_c2" function="crossing" crossingEdges="g10_g00 g00_g10">
        <lane id=":g10_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="667.50,223.50 667.50,216.50" outlineShape="665.50,223.60 665.50,216.40 669.50,216.50 669.50,224.02 668.86,223.81"/>
    </edge>
    <edge id=":g10_w0" function="walkingarea">
        <lane id=":g10_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="665.50,223.50 665.50,225.50 674.50,234.50 676.50,234.50 676.19,231.14 675.28,228.39 673.75,226.25 671.61,224.72 668.86,223.81"/>
    </edge>
    <edge id=":g10_w1" function="walkingarea">
        <lane id=":g10_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="683.50,234.50 685.50,234.50 694.50,225.50 694.50,223.50 691.14,223.81 688.39,224.72 686.25,226.25 684.72,228.39 683.81,231.14"/>
    </edge>
    <edge id=":g10_w2" function="walkingarea">
        <lane id=":g10_w2_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="690.50,216.50 694.50,216.50 694.50,214.50 665.50,214.50 665.50,216.50 669.50,216.50"/>
    </edge>
    <edge id=":g11_0" function="internal">
        <lane id=":g11_0_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="678.25,314.50 677.45,308.92 675.06,304.94 671.08,302.55 669.50,302.32"/>
    </edge>
    <edge id=":g11_1" function="internal">
        <lane id=":g11_1_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="678.25,314.50 678.25,285.50"/>
    </edge>
    <edge id=":g11_2" function="internal">
        <lane id=":g11_2_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="678.25,314.50 679.11,308.49"/>
    </edge>
    <edge id=":g11_12" function="internal">
        <lane id=":g11_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="669.50,302.32 665.50,301.75"/>
    </edge>
    <edge id=":g11_13" function="internal">
        <lane id=":g11_13_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="679.11,308.49 679.27,307.39 682.31,302.31 687.39,299.27 694.50,298.25"/>
    </edge>
    <edge id=":g11_3" function="internal">
        <lane id=":g11_3_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="694.50,301.75 688.92,302.55 684.94,304.94 682.55,308.92 682.32,310.50"/>
    </edge>
    <edge id=":g11_4" function="internal">
        <lane id=":g11_4_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="694.50,301.75 665.50,301.75"/>
    </edge>
    <edge id=":g11_5" function="internal">
        <lane id=":g11_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="694.50,301.75 688.49,300.89"/>
    </edge>
    <edge id=":g11_14" function="internal">
        <lane id=":g11_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="682.32,310.50 681.75,314.50"/>
    </edge>
    <edge id=":g11_15" function="internal">
        <lane id=":g11_15_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="688.49,300.89 687.39,300.73 682.31,297.69 679.27,292.61 678.25,285.50"/>
    </edge>
    <edge id=":g11_6" function="internal">
        <lane id=":g11_6_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="681.75,285.50 682.55,291.08 684.94,295.06 688.92,297.45 690.50,297.68"/>
    </edge>
    <edge id=":g11_7" function="internal">
        <lane id=":g11_7_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="681.75,285.50 681.75,314.50"/>
    </edge>
    <edge id=":g11_8" function="internal">
        <lane id=":g11_8_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="681.75,285.50 680.89,291.51"/>
    </edge>
    <edge id=":g11_16" function="internal">
        <lane id=":g11_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="690.50,297.68 694.50,298.25"/>
    </edge>
    <edge id=":g11_17" function="internal">
        <lane id=":g11_17_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="680.89,291.51 680.73,292.61 677.69,297.69 672.61,300.73 665.50,301.75"/>
    </edge>
    <edge id=":g11_9" function="internal">
        <lane id=":g11_9_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="665.50,298.25 671.08,297.45 675.06,295.06 677.45,291.08 677.68,289.50"/>
    </edge>
    <edge id=":g11_10" function="internal">
        <lane id=":g11_10_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="665.50,298.25 694.50,298.25"/>
    </edge>
    <edge id=":g11_11" function="internal">
        <lane id=":g11_11_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="665.50,298.25 671.51,299.11"/>
    </edge>
    <edge id=":g11_18" function="internal">
        <lane id=":g11_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="677.68,289.50 678.25,285.50"/>
    </edge>
    <edge id=":g11_19" function="internal">
        <lane id=":g11_19_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="671.51,299.11 672.61,299.27 677.69,302.31 680.73,307.39 681.75,314.50"/>
    </edge>
    <edge id=":g11_c0" function="crossing" crossingEdges="g11_g12 g12_g11">
        <lane id=":g11_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="683.50,312.50 676.50,312.50" outlineShape="683.50,314.50 676.50,314.50 676.19,311.14 675.98,310.50 684.02,310.50 683.81,311.14"/>
    </edge>
    <edge id=":g11_c1" function="crossing" crossingEdges="g11_g21 g21_g11">
        <lane id=":g11_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="692.50,296.50 692.50,303.50" outlineShape="694.50,296.50 694.50,303.50 691.14,303.81 690.50,304.02 690.50,295.98 691.14,296.19"/>
    </edge>
    <edge id=":g11_c2" function="crossing" crossingEdges="g11_g10 g10_g11">
        <lane id=":g11_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="676.50,287.50 683.50,287.50" outlineShape="676.50,285.50 683.50,285.50 683.81,288.86 684.02,289.50 675.98,289.50 676.19,288.86"/>
    </edge>
    <edge id=":g11_c3" function="crossing" crossingEdges="g11_g01 g01_g11">
        <lane id=":g11_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="667.50,303.50 667.50,296.50" outlineShape="665.50,303.50 665.50,296.50 668.86,296.19 669.50,295.98 669.50,304.02 668.86,303.81"/>
    </edge>
    <edge id=":g11_w0" function="walkingarea">
        <lane id=":g11_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="665.50,303.50 665.50,305.50 674.50,314.50 676.50,314.50 676.19,311.14 675.28,308.39 673.75,306.25 671.61,304.72 668.86,303.81"/>
    </edge>
    <edge id=":g11_w1" function="walkingarea">
        <lane id=":g11_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="683.50,314.50 685.50,314.50 694.50,305.50 694.50,303.50 691.14,303.81 688.39,304.72 686.25,306.25 684.72,308.39 683.81,311.14"/>
    </edge>
    <edge id=":g11_w2" function="walkingarea">
        <lane id=":g11_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="694.50,296.50 694.50,294.50 685.50,285.50 683.50,285.50 683.81,288.86 684.72,291.61 686.25,293.75 688.39,295.28 691.14,296.19"/>
    </edge>
    <edge id=":g11_w3" function="walkingarea">
        <lane id=":g11_w3_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="676.50,285.50 674.50,285.50 665.50,294.50 665.50,296.50 668.86,296.19 671.61,295.28 673.75,293.75 675.28,291.61 676.19,288.86"/>
    </edge>
    <edge id=":g12_0" function="internal">
        <lane id=":g12_0_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="694.50,381.75 665.50,381.75"/>
    </edge>
    <edge id=":g12_1" function="internal">
        <lane id=":g12_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="694.50,381.75 688.49,380.89"/>
    </edge>
    <edge id=":g12_6" function="internal">
        <lane id=":g12_6_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="688.49,380.89 687.39,380.73 682.31,377.69 679.27,372.61 678.25,365.50"/>
    </edge>
    <edge id=":g12_2" function="internal">
        <lane id=":g12_2_0" index="0" disallow="pedestrian" speed="8.33" length="20.56" width="3.50" shape="681.75,365.50 682.55,371.08 684.94,375.06 688.92,377.45 694.50,378.25"/>
    </edge>
    <edge id=":g12_3" function="internal">
        <lane id=":g12_3_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="681.75,365.50 680.73,372.61 677.69,377.69 672.61,380.73 665.50,381.75"/>
    </edge>
    <edge id=":g12_4" function="internal">
        <lane id=":g12_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="665.50,378.25 671.08,377.45 675.06,375.06 677.45,371.08 677.68,369.50"/>
    </edge>
    <edge id=":g12_5" function="internal">
        <lane id=":g12_5_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="665.50,378.25 694.50,378.25"/>
    </edge>
    <edge id=":g12_7" function="internal">
        <lane id=":g12_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="677.68,369.50 678.25,365.50"/>
    </edge>
    <edge id=":g12_c0" function="crossing" crossingEdges="g12_g22 g22_g12">
        <lane id=":g12_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="692.50,376.50 692.50,383.50" outlineShape="694.50,376.50 694.50,383.50 690.50,383.50 690.50,375.98 691.14,376.19"/>
    </edge>
    <edge id=":g12_c1" function="crossing" crossingEdges="g12_g11 g11_g12">
        <lane id=":g12_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="676.50,367.50 683.50,367.50" outlineShape="676.50,365.50 683.50,365.50 683.81,368.86 684.02,369.50 675.98,369.50 676.19,368.86"/>
    </edge>
    <edge id=":g12_c2" function="crossing" crossingEdges="g12_g02 g02_g12">
        <lane id=":g12_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="667.50,383.50 667.50,376.50" outlineShape="665.50,383.50 665.50,376.50 668.86,376.19 669.50,375.98 669.50,383.50"/>
    </edge>
    <edge id=":g12_w0" function="walkingarea">
        <lane id=":g12_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="669.50,383.50 665.50,383.50 665.50,385.50 694.50,385.50 694.50,383.50 690.50,383.50"/>
    </edge>
    <edge id=":g12_w1" function="walkingarea">
        <lane id=":g12_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="694.50,376.50 694.50,374.50 685.50,365.50 683.50,365.50 683.81,368.86 684.72,371.61 686.25,373.75 688.39,375.28 691.14,376.19"/>
    </edge>
    <edge id=":g12_w2" function="walkingarea">
        <lane id=":g12_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="676.50,365.50 674.50,365.50 665.50,374.50 665.50,376.50 668.86,376.19 671.61,375.28 673.75,373.75 675.28,371.61 676.19,368.86"/>
    </edge>
    <edge id=":g20_0" function="internal">
        <lane id=":g20_0_0" index="0" disallow="pedestrian" speed="8.33" length="0.74" width="3.50" shape="754.89,225.63 754.75,225.46 754.65,225.35 754.54,225.25 754.37,225.11"/>
    </edge>
    <edge id=":g20_1" function="internal">
        <lane id=":g20_1_0" index="0" disallow="pedestrian" speed="8.33" length="1.42" width="3.50" shape="756.59,222.40 756.92,222.67 757.13,222.87 757.33,223.08 757.60,223.41"/>
    </edge>
    <edge id=":g20_c0" function="crossing" crossingEdges="g20_g21 g21_g20">
        <lane id=":g20_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="757.68,220.75 752.27,225.19" outlineShape="758.95,222.30 753.54,226.74 752.49,227.40 751.99,228.01 753.54,226.74 751.00,223.65 756.41,219.21 758.97,219.51 757.70,221.05 757.99,221.29 758.20,221.47 758.37,221.63 758.53,221.80 758.71,222.01"/>
    </edge>
    <edge id=":g20_w0" function="walkingarea">
        <lane id=":g20_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="753.26,226.46 751.99,228.01 753.54,226.74 753.48,226.67 753.44,226.63 753.41,226.59 753.37,226.56 753.33,226.52"/>
    </edge>
    <edge id=":g20_w1" function="walkingarea">
        <lane id=":g20_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.67" width="4.00" shape="758.95,222.30 760.49,221.03 760.20,220.67 759.98,220.42 759.79,220.21 759.58,220.02 759.33,219.80 758.97,219.51 757.70,221.05 757.99,221.29 758.20,221.47 758.37,221.63 758.53,221.80 758.71,222.01"/>
    </edge>
    <edge id=":g21_0" function="internal">
        <lane id=":g21_0_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="758.25,314.50 757.45,308.92 755.06,304.94 751.08,302.55 749.50,302.32"/>
    </edge>
    <edge id=":g21_1" function="internal">
        <lane id=":g21_1_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="758.25,314.50 758.25,285.50"/>
    </edge>
    <edge id=":g21_6" function="internal">
        <lane id=":g21_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="749.50,302.32 745.50,301.75"/>
    </edge>
    <edge id=":g21_2" function="internal">
        <lane id=":g21_2_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="761.75,285.50 761.75,314.50"/>
    </edge>
    <edge id=":g21_3" function="internal">
        <lane id=":g21_3_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="761.75,285.50 760.89,291.51"/>
    </edge>
    <edge id=":g21_7" function="internal">
        <lane id=":g21_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="760.89,291.51 760.73,292.61 757.69,297.69 752.61,300.73 745.50,301.75"/>
    </edge>
    <edge id=":g21_4" function="internal">
        <lane id=":g21_4_0" index="0" disallow="pedestrian" speed="8.33" length="20.56" width="3.50" shape="745.50,298.25 751.08,297.45 755.06,295.06 757.45,291.08 758.25,285.50"/>
    </edge>
    <edge id=":g21_5" function="internal">
        <lane id=":g21_5_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="745.50,298.25 752.61,299.27 757.69,302.31 760.73,307.39 761.75,314.50"/>
    </edge>
    <edge id=":g21_c0" function="crossing" crossingEdges="g21_g22 g22_g21">
        <lane id=":g21_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="763.50,312.50 756.50,312.50" outlineShape="763.50,314.50 756.50,314.50 756.19,311.14 755.98,310.50 763.50,310.50"/>
    </edge>
    <edge id=":g21_c1" function="crossing" crossingEdges="g21_g20 g20_g21">
        <lane id=":g21_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="756.50,287.50 763.50,287.50" outlineShape="756.50,285.50 763.50,285.50 763.50,289.50 755.98,289.50 756.19,288.86"/>
    </edge>
    <edge id=":g21_c2" function="crossing" crossingEdges="g21_g11 g11_g21">
        <lane id=":g21_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="747.50,303.50 747.50,296.50" outlineShape="745.50,303.50 745.50,296.50 748.86,296.19 749.50,295.98 749.50,304.02 748.86,303.81"/>
    </edge>
    <edge id=":g21_w0" function="walkingarea">
        <lane id=":g21_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="745.50,303.50 745.50,305.50 754.50,314.50 756.50,314.50 756.19,311.14 755.28,308.39 753.75,306.25 751.61,304.72 748.86,303.81"/>
    </edge>
    <edge id=":g21_w1" function="walkingarea">
        <lane id=":g21_w1_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="763.50,310.50 763.50,314.50 765.50,314.50 765.50,285.50 763.50,285.50 763.50,289.50"/>
    </edge>
    <edge id=":g21_w2" function="walkingarea">
        <lane id=":g21_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="756.50,285.50 754.50,285.50 745.50,294.50 745.50,296.50 748.86,296.19 751.61,295.28 753.75,293.75 755.28,291.61 756.19,288.86"/>
    </edge>
    <edge id=":g22_0" function="internal">
        <lane id=":g22_0_0" index="0" disallow="pedestrian" speed="8.33" length="1.42" width="3.50" shape="757.60,376.59 757.33,376.92 757.13,377.13 756.92,377.33 756.59,377.60"/>
    </edge>
    <edge id=":g22_1" function="internal">
        <lane id=":g22_1_0" index="0" disallow="pedestrian" speed="8.33" length="0.74" width="3.50" shape="754.37,374.89 754.54,374.75 754.65,374.65 754.75,374.54 754.89,374.37"/>
    </edge>
    <edge id=":g22_c0" function="crossing" crossingEdges="g22_g21 g21_g22">
        <lane id=":g22_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="752.27,374.81 757.68,379.25" outlineShape="753.54,373.26 758.95,377.70 758.97,380.49 759.33,380.20 759.58,379.98 759.79,379.79 759.98,379.58 760.20,379.33 760.49,378.97 759.03,377.77 756.41,380.79 751.00,376.35 752.49,372.60 753.26,373.54 753.37,373.44 753.44,373.37"/>
    </edge>
    <edge id=":g22_w0" function="walkingarea">
        <lane id=":g22_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.67" width="4.00" shape="757.70,378.95 758.97,380.49 759.33,380.20 759.58,379.98 759.79,379.79 759.98,379.58 760.20,379.33 760.49,378.97 758.95,377.70 758.71,377.99 758.53,378.20 758.37,378.37 758.20,378.53 757.99,378.71"/>
    </edge>
    <edge id=":g22_w1" function="walkingarea">
        <lane id=":g22_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="753.54,373.26 751.99,371.99 753.26,373.54 753.33,373.48 753.37,373.44 753.41,373.41 753.44,373.37 753.48,373.33"/>
    </edge>
    <edge id=":h0_0" function="internal">
        <lane id=":h0_0_0" index="0" disallow="pedestrian bicycle" speed="11.04" length="21.63" width="3.50" shape="539.06,303.66 534.05,304.02 529.71,306.13 526.02,310.02 522.98,315.68"/>
    </edge>
    <edge id=":h0_1" function="internal">
        <lane id=":h0_1_0" index="0" disallow="pedestrian bicycle" speed="15.20" length="33.62" width="3.50" shape="539.06,303.66 528.16,301.88 519.69,298.96 513.65,294.89 510.05,289.68"/>
        <lane id=":h0_1_1" index="1" disallow="pedestrian bicycle" speed="14.73" length="31.51" width="3.50" shape="539.06,303.66 529.84,301.95 522.48,298.82 516.95,294.28 513.28,288.34"/>
    </edge>
    <edge id=":h0_3" function="internal">
        <lane id=":h0_3_0" index="0" disallow="pedestrian bicycle" speed="10.94" length="21.23" width="3.50" shape="522.98,284.32 525.99,289.98 529.59,293.88 533.79,296.01 538.58,296.38"/>
    </edge>
    <edge id=":h0_4" function="internal">
        <lane id=":h0_4_0" index="0" disallow="pedestrian bicycle" speed="18.66" length="32.67" width="3.50" shape="522.98,284.32 526.21,293.12 527.28,300.00 526.21,306.88 522.98,315.68"/>
        <lane id=":h0_4_1" index="1" disallow="pedestrian bicycle" speed="17.89" length="29.97" width="3.50" shape="519.75,285.66 522.83,293.87 523.86,300.00 522.83,306.13 519.75,314.34"/>
        <lane id=":h0_4_2" index="2" disallow="pedestrian bicycle" speed="17.05" length="27.17" width="3.50" shape="516.51,287.00 519.31,294.44 520.24,300.00 519.31,305.56 516.51,313.00"/>
    </edge>
    <edge id=":h0_7" function="internal">
        <lane id=":h0_7_0" index="0" disallow="pedestrian bicycle" speed="14.22" length="18.78" width="3.50" shape="506.81,308.99 508.74,303.84 509.39,300.00 508.74,296.16 506.81,291.01"/>
        <lane id=":h0_7_1" index="1" disallow="pedestrian bicycle" speed="15.22" length="21.58" width="3.50" shape="510.05,310.32 512.27,304.41 513.01,300.00 512.27,295.59 510.05,289.68"/>
    </edge>
    <edge id=":h0_9" function="internal">
        <lane id=":h0_9_0" index="0" disallow="pedestrian bicycle" speed="14.63" length="4.56" width="3.50" shape="513.28,311.66 515.66,307.78"/>
    </edge>
    <edge id=":h0_10" function="internal">
        <lane id=":h0_10_0" index="0" disallow="pedestrian bicycle" speed="14.63" length="26.51" width="3.50" shape="515.66,307.78 516.92,305.72 522.36,301.19 529.58,298.08 538.58,296.38"/>
    </edge>
    <edge id=":h1_0" function="internal">
        <lane id=":h1_0_0" index="0" disallow="pedestrian bicycle" speed="7.00" length="16.33" width="3.50" shape="472.44,437.80 471.05,442.74 471.79,445.68 474.68,446.61 479.70,445.53"/>
    </edge>
    <edge id=":h1_1" function="internal">
        <lane id=":h1_1_0" index="0" disallow="pedestrian bicycle" speed="20.94" length="41.32" width="3.50" shape="472.44,437.80 467.02,448.92 460.91,457.80 454.11,464.42 446.61,468.79"/>
        <lane id=":h1_1_1" index="1" disallow="pedestrian bicycle" speed="20.24" length="38.58" width="3.50" shape="469.20,436.46 464.11,446.96 458.43,455.31 452.15,461.51 445.27,465.56"/>
        <lane id=":h1_1_2" index="2" disallow="pedestrian bicycle" speed="19.51" length="35.83" width="3.50" shape="465.97,435.12 461.21,445.00 455.95,452.83 450.19,458.60 443.93,462.32"/>
    </edge>
    <edge id=":h1_4" function="internal">
        <lane id=":h1_4_0" index="0" disallow="pedestrian bicycle" speed="17.16" length="27.61" width="3.50" shape="439.92,452.62 444.31,449.88 448.50,445.38 452.48,439.12 456.27,431.11"/>
        <lane id=":h1_4_1" index="1" disallow="pedestrian bicycle" speed="17.98" length="30.35" width="3.50" shape="441.25,455.86 446.27,452.79 450.98,447.87 455.39,441.08 459.50,432.44"/>
        <lane id=":h1_4_2" index="2" disallow="pedestrian bicycle" speed="18.34" length="31.61" width="3.50" shape="441.25,455.86 448.18,452.16 454.07,447.25 458.92,441.13 462.74,433.78"/>
    </edge>
    <edge id=":h1_7" function="internal">
        <lane id=":h1_7_0" index="0" disallow="pedestrian bicycle" speed="20.84" length="39.50" width="3.50" shape="442.59,459.09 479.70,445.53"/>
    </edge>
    <edge id=":h2_0" function="internal">
        <lane id=":h2_0_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="1.59" width="3.50" shape="300.96,527.56 300.38,527.59 299.99,527.60 299.59,527.59 299.02,527.56"/>
        <lane id=":h2_0_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="1.59" width="3.50" shape="300.79,524.07 300.31,524.09 299.99,524.10 299.67,524.09 299.20,524.07"/>
        <lane id=":h2_0_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="1.59" width="3.50" shape="300.61,520.57 300.24,520.59 299.99,520.59 299.74,520.59 299.37,520.57"/>
    </edge>
    <edge id=":h2_3" function="internal">
        <lane id=":h2_3_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="0.53" width="3.50" shape="299.91,510.08 299.96,510.09 300.00,510.09 300.03,510.09 300.09,510.08"/>
        <lane id=":h2_3_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="0.53" width="3.50" shape="299.73,513.58 299.89,513.59 300.00,513.59 300.10,513.59 300.26,513.58"/>
        <lane id=":h2_3_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="0.53" width="3.50" shape="299.55,517.07 299.82,517.09 300.00,517.09 300.17,517.09 300.44,517.08"/>
    </edge>
    <edge id=":h3_0" function="internal">
        <lane id=":h3_0_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="1.44" width="3.50" shape="139.67,461.56 139.28,461.21 139.03,460.96 138.78,460.70 138.43,460.32"/>
        <lane id=":h3_0_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="1.44" width="3.50" shape="142.03,458.97 141.71,458.69 141.50,458.48 141.30,458.27 141.01,457.96"/>
        <lane id=":h3_0_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="1.44" width="3.50" shape="144.39,456.39 144.14,456.17 143.98,456.01 143.82,455.85 143.60,455.60"/>
    </edge>
    <edge id=":h3_3" function="internal">
        <lane id=":h3_3_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="0.48" width="3.50" shape="151.36,448.53 151.39,448.56 151.41,448.58 151.44,448.61 151.47,448.64"/>
        <lane id=":h3_3_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="0.48" width="3.50" shape="148.77,450.88 148.87,450.99 148.94,451.06 149.01,451.13 149.11,451.22"/>
        <lane id=":h3_3_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="0.48" width="3.50" shape="146.19,453.24 146.35,453.42 146.46,453.53 146.58,453.65 146.75,453.81"/>
    </edge>
    <edge id=":h4_0" function="internal">
        <lane id=":h4_0_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="1.59" width="3.50" shape="72.44,300.96 72.41,300.38 72.40,299.99 72.41,299.59 72.44,299.02"/>
        <lane id=":h4_0_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="1.59" width="3.50" shape="75.93,300.79 75.91,300.31 75.90,299.99 75.91,299.67 75.93,299.20"/>
        <lane id=":h4_0_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="1.59" width="3.50" shape="79.43,300.61 79.41,300.24 79.41,299.99 79.41,299.74 79.43,299.37"/>
    </edge>
    <edge id=":h4_3" function="internal">
        <lane id=":h4_3_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="0.53" width="3.50" shape="89.92,299.91 89.91,299.96 89.91,300.00 89.91,300.03 89.92,300.09"/>
        <lane id=":h4_3_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="0.53" width="3.50" shape="86.42,299.73 86.41,299.89 86.41,300.00 86.41,300.10 86.42,300.26"/>
        <lane id=":h4_3_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="0.53" width="3.50" shape="82.93,299.55 82.91,299.82 82.91,300.00 82.91,300.17 82.92,300.44"/>
    </edge>
    <edge id=":h5_0" function="internal">
        <lane id=":h5_0_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="0.48" width="3.50" shape="151.47,151.36 151.44,151.39 151.42,151.41 151.39,151.44 151.36,151.47"/>
        <lane id=":h5_0_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="0.48" width="3.50" shape="149.12,148.77 149.01,148.87 148.94,148.94 148.87,149.01 148.78,149.11"/>
        <lane id=":h5_0_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="0.48" width="3.50" shape="146.76,146.19 146.58,146.35 146.47,146.46 146.35,146.58 146.19,146.75"/>
    </edge>
    <edge id=":h5_3" function="internal">
        <lane id=":h5_3_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="1.44" width="3.50" shape="138.44,139.67 138.79,139.28 139.04,139.03 139.30,138.78 139.68,138.43"/>
        <lane id=":h5_3_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="1.44" width="3.50" shape="141.03,142.03 141.31,141.71 141.52,141.50 141.73,141.30 142.04,141.01"/>
        <lane id=":h5_3_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="1.44" width="3.50" shape="143.61,144.39 143.83,144.14 143.99,143.98 144.15,143.82 144.40,143.60"/>
    </edge>
    <edge id=":h6_0" function="internal">
        <lane id=":h6_0_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="0.53" width="3.50" shape="300.09,89.92 300.04,89.91 300.00,89.91 299.97,89.91 299.91,89.92"/>
        <lane id=":h6_0_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="0.53" width="3.50" shape="300.27,86.42 300.11,86.41 300.00,86.41 299.90,86.41 299.74,86.42"/>
        <lane id=":h6_0_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="0.53" width="3.50" shape="300.45,82.93 300.18,82.91 300.00,82.91 299.83,82.91 299.56,82.92"/>
    </edge>
    <edge id=":h6_3" function="internal">
        <lane id=":h6_3_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="1.59" width="3.50" shape="299.04,72.44 299.62,72.41 300.01,72.40 300.41,72.41 300.98,72.44"/>
        <lane id=":h6_3_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="1.59" width="3.50" shape="299.21,75.93 299.69,75.91 300.01,75.90 300.33,75.91 300.80,75.93"/>
        <lane id=":h6_3_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="1.59" width="3.50" shape="299.39,79.43 299.76,79.41 300.01,79.41 300.26,79.41 300.63,79.43"/>
    </edge>
    <edge id=":h7_0" function="internal">
        <lane id=":h7_0_0" index="0" disallow="pedestrian bicycle" speed="17.16" length="27.61" width="3.50" shape="456.27,168.89 452.48,160.88 448.50,154.62 444.31,150.12 439.92,147.38"/>
        <lane id=":h7_0_1" index="1" disallow="pedestrian bicycle" speed="17.98" length="30.35" width="3.50" shape="459.50,167.56 455.39,158.92 450.98,152.13 446.27,147.21 441.25,144.14"/>
        <lane id=":h7_0_2" index="2" disallow="pedestrian bicycle" speed="18.76" length="33.09" width="3.50" shape="462.74,166.22 458.30,156.96 453.46,149.65 448.23,144.30 442.59,140.91"/>
    </edge>
    <edge id=":h7_3" function="internal">
        <lane id=":h7_3_0" index="0" disallow="pedestrian bicycle" speed="7.00" length="16.33" width="3.50" shape="479.70,154.47 474.68,153.39 471.79,154.32 471.05,157.26 472.44,162.20"/>
    </edge>
    <edge id=":h7_4" function="internal">
        <lane id=":h7_4_0" index="0" disallow="pedestrian bicycle" speed="20.84" length="39.94" width="3.50" shape="479.70,154.47 473.43,153.48 463.23,152.47 451.31,150.68 439.92,147.38"/>
        <lane id=":h7_4_1" index="1" disallow="pedestrian bicycle" speed="20.84" length="39.94" width="3.50" shape="479.70,154.47 441.25,144.14"/>
        <lane id=":h7_4_2" index="2" disallow="pedestrian bicycle" speed="20.84" length="39.94" width="3.50" shape="479.70,154.47 442.59,140.91"/>
    </edge>
    <edge id=":h7_7" function="internal">
        <lane id=":h7_7_0" index="0" disallow="pedestrian bicycle" speed="20.94" length="41.32" width="3.50" shape="446.61,131.21 454.11,135.58 460.91,142.20 467.02,151.08 472.44,162.20"/>
        <lane id=":h7_7_1" index="1" disallow="pedestrian bicycle" speed="20.24" length="38.58" width="3.50" shape="445.27,134.44 452.15,138.49 458.43,144.69 464.11,153.04 469.20,163.54"/>
        <lane id=":h7_7_2" index="2" disallow="pedestrian bicycle" speed="19.51" length="35.83" width="3.50" shape="443.93,137.68 450.19,141.40 455.95,147.17 461.21,155.00 465.97,164.88"/>
    </edge>

    <edge id="g00_g01" from="g00" to="g01" priority="1">
        <lane id="g00_g01_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="604.50,234.50 604.50,285.50"/>
        <lane id="g00_g01_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="601.75,234.50 601.75,285.50"/>
    </edge>
    <edge id="g00_g10" from="g00" to="g10" priority="1">
        <lane id="g00_g10_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="614.50,215.50 665.50,215.50"/>
        <lane id="g00_g10_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="614.50,218.25 665.50,218.25"/>
    </edge>
    <edge id="g00_h7" from="g00" to="h7" priority="2" shape="600.00,220.00 560.00,180.00 455.60,144.40">
        <lane id="g00_h7_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="123.22" width="3.50" shape="586.90,209.37 559.05,181.53 479.70,154.47"/>
    </edge>
    <edge id="g01_g00" from="g01" to="g00" priority="1">
        <lane id="g01_g00_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="595.50,285.50 595.50,234.50"/>
        <lane id="g01_g00_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="598.25,285.50 598.25,234.50"/>
    </edge>
    <edge id="g01_g02" from="g01" to="g02" priority="1">
        <lane id="g01_g02_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="604.50,314.50 604.50,365.50"/>
        <lane id="g01_g02_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="601.75,314.50 601.75,365.50"/>
    </edge>
    <edge id="g01_g11" from="g01" to="g11" priority="1">
        <lane id="g01_g11_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="614.50,295.50 665.50,295.50"/>
        <lane id="g01_g11_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="614.50,298.25 665.50,298.25"/>
    </edge>
    <edge id="g01_h0" from="g01" to="h0" priority="2" shape="600.00,300.00 560.00,304.00 520.00,300.00">
        <lane id="g01_h0_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="46.60" width="3.50" shape="585.42,303.22 560.00,305.76 539.06,303.66"/>
    </edge>
    <edge id="g02_g01" from="g02" to="g01" priority="1">
        <lane id="g02_g01_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="595.50,365.50 595.50,314.50"/>
        <lane id="g02_g01_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="598.25,365.50 598.25,314.50"/>
    </edge>
    <edge id="g02_g12" from="g02" to="g12" priority="1">
        <lane id="g02_g12_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="614.50,375.50 665.50,375.50"/>
        <lane id="g02_g12_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="614.50,378.25 665.50,378.25"/>
    </edge>
    <edge id="g10_g00" from="g10" to="g00" priority="1">
        <lane id="g10_g00_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="665.50,224.50 614.50,224.50"/>
        <lane id="g10_g00_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="665.50,221.75 614.50,221.75"/>
    </edge>
    <edge id="g10_g11" from="g10" to="g11" priority="1">
        <lane id="g10_g11_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="684.50,234.50 684.50,285.50"/>
        <lane id="g10_g11_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="681.75,234.50 681.75,285.50"/>
    </edge>
    <edge id="g10_g20" from="g10" to="g20" priority="1" shape="680.00,220.00 746.00,220.00 748.73,220.27 751.36,221.07 753.78,222.36 755.90,224.10">
        <lane id="g10_g20_0" index="0" allow="pedestrian" speed="8.33" length="64.09" width="2.00" shape="694.50,215.50 746.22,215.50 749.61,215.84 753.09,216.89 756.29,218.60 758.34,220.28"/>
        <lane id="g10_g20_1" index="1" disallow="pedestrian" speed="8.33" length="64.09" width="3.50" shape="694.50,218.25 746.09,218.25 749.07,218.55 752.03,219.45 754.76,220.90 756.59,222.40"/>
    </edge>
    <edge id="g11_g01" from="g11" to="g01" priority="1">
        <lane id="g11_g01_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="665.50,304.50 614.50,304.50"/>
        <lane id="g11_g01_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="665.50,301.75 614.50,301.75"/>
    </edge>
    <edge id="g11_g10" from="g11" to="g10" priority="1">
        <lane id="g11_g10_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="675.50,285.50 675.50,234.50"/>
        <lane id="g11_g10_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="678.25,285.50 678.25,234.50"/>
    </edge>
    <edge id="g11_g12" from="g11" to="g12" priority="1">
        <lane id="g11_g12_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="684.50,314.50 684.50,365.50"/>
        <lane id="g11_g12_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="681.75,314.50 681.75,365.50"/>
    </edge>
    <edge id="g11_g21" from="g11" to="g21" priority="1">
        <lane id="g11_g21_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="694.50,295.50 745.50,295.50"/>
        <lane id="g11_g21_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="694.50,298.25 745.50,298.25"/>
    </edge>
    <edge id="g12_g02" from="g12" to="g02" priority="1">
        <lane id="g12_g02_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="665.50,384.50 614.50,384.50"/>
        <lane id="g12_g02_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="665.50,381.75 614.50,381.75"/>
    </edge>
    <edge id="g12_g11" from="g12" to="g11" priority="1">
        <lane id="g12_g11_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="675.50,365.50 675.50,314.50"/>
        <lane id="g12_g11_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="678.25,365.50 678.25,314.50"/>
    </edge>
    <edge id="g12_g22" from="g12" to="g22" priority="1" shape="680.00,380.00 746.00,380.00 748.73,379.73 751.36,378.93 753.78,377.64 755.90,375.90">
        <lane id="g12_g22_0" index="0" allow="pedestrian" speed="8.33" length="59.78" width="2.00" shape="694.50,375.50 745.78,375.50 747.85,375.30 749.63,374.75 751.27,373.88 752.63,372.77"/>
        <lane id="g12_g22_1" index="1" disallow="pedestrian" speed="8.33" length="59.78" width="3.50" shape="694.50,378.25 745.91,378.25 748.39,378.01 750.69,377.31 752.80,376.18 754.37,374.89"/>
    </edge>
    <edge id="g20_g10" from="g20" to="g10" priority="1" shape="755.90,224.10 753.78,222.36 751.36,221.07 748.73,220.27 746.00,220.00 680.00,220.00">
        <lane id="g20_g10_0" index="0" allow="pedestrian" speed="8.33" length="59.78" width="2.00" shape="752.63,227.23 751.27,226.12 749.63,225.25 747.85,224.70 745.78,224.50 694.50,224.50"/>
        <lane id="g20_g10_1" index="1" disallow="pedestrian" speed="8.33" length="59.78" width="3.50" shape="754.37,225.11 752.80,223.82 750.69,222.69 748.39,221.99 745.91,221.75 694.50,221.75"/>
    </edge>
    <edge id="g20_g21" from="g20" to="g21" priority="1" shape="755.90,224.10 757.64,226.22 758.93,228.64 759.73,231.27 760.00,234.00 760.00,300.00">
        <lane id="g20_g21_0" index="0" allow="pedestrian" speed="8.33" length="64.09" width="2.00" shape="759.72,221.66 761.40,223.71 763.11,226.91 764.16,230.39 764.50,233.78 764.50,285.50"/>
        <lane id="g20_g21_1" index="1" disallow="pedestrian" speed="8.33" length="64.09" width="3.50" shape="757.60,223.41 759.10,225.24 760.55,227.97 761.45,230.93 761.75,233.91 761.75,285.50"/>
    </edge>
    <edge id="g21_g11" from="g21" to="g11" priority="1">
        <lane id="g21_g11_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.00" shape="745.50,304.50 694.50,304.50"/>
        <lane id="g21_g11_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="745.50,301.75 694.50,301.75"/>
    </edge>
    <edge id="g21_g20" from="g21" to="g20" priority="1" shape="760.00,300.00 760.00,234.00 759.73,231.27 758.93,228.64 757.64,226.22 755.90,224.10">
        <lane id="g21_g20_0" index="0" allow="pedestrian" speed="8.33" length="59.78" width="2.00" shape="755.50,285.50 755.50,234.22 755.30,232.15 754.75,230.37 753.88,228.73 752.77,227.37"/>
        <lane id="g21_g20_1" index="1" disallow="pedestrian" speed="8.33" length="59.78" width="3.50" shape="758.25,285.50 758.25,234.09 758.01,231.61 757.31,229.31 756.18,227.20 754.89,225.63"/>
    </edge>
    <edge id="g21_g22" from="g21" to="g22" priority="1" shape="760.00,300.00 760.00,366.00 759.73,368.73 758.93,371.36 757.64,373.78 755.90,375.90">
        <lane id="g21_g22_0" index="0" allow="pedestrian" speed="8.33" length="64.09" width="2.00" shape="764.50,314.50 764.50,366.22 764.16,369.61 763.11,373.09 761.40,376.29 759.72,378.34"/>
        <lane id="g21_g22_1" index="1" disallow="pedestrian" speed="8.33" length="64.09" width="3.50" shape="761.75,314.50 761.75,366.09 761.45,369.07 760.55,372.03 759.10,374.76 757.60,376.59"/>
    </edge>
    <edge id="g22_g12" from="g22" to="g12" priority="1" shape="755.90,375.90 753.78,377.64 751.36,378.93 748.73,379.73 746.00,380.00 680.00,380.00">
        <lane id="g22_g12_0" index="0" allow="pedestrian" speed="8.33" length="64.09" width="2.00" shape="758.34,379.72 756.29,381.40 753.09,383.11 749.61,384.16 746.22,384.50 694.50,384.50"/>
        <lane id="g22_g12_1" index="1" disallow="pedestrian" speed="8.33" length="64.09" width="3.50" shape="756.59,377.60 754.76,379.10 752.03,380.55 749.07,381.45 746.09,381.75 694.50,381.75"/>
    </edge>
    <edge id="g22_g21" from="g22" to="g21" priority="1" shape="755.90,375.90 757.64,373.78 758.93,371.36 759.73,368.73 760.00,366.00 760.00,300.00">
        <lane id="g22_g21_0" index="0" allow="pedestrian" speed="8.33" length="59.78" width="2.00" shape="752.77,372.63 753.88,371.27 754.75,369.63 755.30,367.85 755.50,365.78 755.50,314.50"/>
        <lane id="g22_g21_1" index="1" disallow="pedestrian" speed="8.33" length="59.78" width="3.50" shape="754.89,374.37 756.18,372.80 757.31,370.69 758.01,368.39 758.25,365.91 758.25,314.50"/>
    </edge>
    <edge id="h0_g01" from="h0" to="g01" priority="2" shape="520.00,300.00 560.00,296.00 600.00,300.00">
        <lane id="h0_g01_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="46.61" width="3.50" shape="538.58,296.38 560.00,294.24 584.97,296.74"/>
    </edge>
    <edge id="h0_h1" from="h0" to="h1" priority="5">
        <lane id="h0_h1_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="132.17" width="3.50" shape="522.98,315.68 472.44,437.80"/>
        <lane id="h0_h1_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="132.17" width="3.50" shape="519.75,314.34 469.20,436.46"/>
        <lane id="h0_h1_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="132.17" width="3.50" shape="516.51,313.00 465.97,435.12"/>
    </edge>
    <edge id="h0_h7" from="h0" to="h7" priority="5">
        <lane id="h0_h7_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="132.17" width="3.50" shape="506.81,291.01 456.27,168.89"/>
        <lane id="h0_h7_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="132.17" width="3.50" shape="510.05,289.68 459.50,167.56"/>
        <lane id="h0_h7_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="132.17" width="3.50" shape="513.28,288.34 462.74,166.22"/>
    </edge>
    <edge id="h1_g02" from="h1" to="g02" priority="2" shape="455.60,455.60 560.00,420.00 600.00,380.00">
        <lane id="h1_g02_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="123.22" width="3.50" shape="479.70,445.53 559.05,418.47 586.90,390.63"/>
    </edge>
    <edge id="h1_h0" from="h1" to="h0" priority="5">
        <lane id="h1_h0_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="132.17" width="3.50" shape="456.27,431.11 506.81,308.99"/>
        <lane id="h1_h0_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="132.17" width="3.50" shape="459.50,432.44 510.05,310.32"/>
        <lane id="h1_h0_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="132.17" width="3.50" shape="462.74,433.78 513.28,311.66"/>
    </edge>
    <edge id="h1_h2" from="h1" to="h2" priority="5" shape="455.60,455.60 305.35,517.78 304.06,518.25 302.73,518.58 301.37,518.78 300.00,518.85">
        <lane id="h1_h2_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="156.02" width="3.50" shape="446.61,468.79 308.69,525.87 306.62,526.63 304.42,527.17 302.23,527.50 300.96,527.56"/>
        <lane id="h1_h2_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="156.02" width="3.50" shape="445.27,465.56 307.36,522.63 305.60,523.28 303.75,523.74 301.89,524.01 300.79,524.07"/>
        <lane id="h1_h2_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="156.02" width="3.50" shape="443.93,462.32 306.02,519.40 304.57,519.93 303.07,520.30 301.54,520.52 300.61,520.57"/>
    </edge>
    <edge id="h2_h1" from="h2" to="h1" priority="5" shape="300.00,518.85 301.37,518.78 302.73,518.58 304.06,518.25 305.35,517.78 455.60,455.60">
        <lane id="h2_h1_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="152.42" width="3.50" shape="300.09,510.08 300.51,510.06 301.04,509.99 301.50,509.87 302.18,509.62 439.92,452.62"/>
        <lane id="h2_h1_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="152.42" width="3.50" shape="300.26,513.58 300.85,513.55 301.71,513.42 302.52,513.22 303.45,512.89 441.25,455.86"/>
        <lane id="h2_h1_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="152.42" width="3.50" shape="300.44,517.08 301.20,517.04 302.39,516.86 303.55,516.57 304.72,516.15 442.59,459.09"/>
    </edge>
    <edge id="h2_h3" from="h2" to="h3" priority="5" shape="300.00,518.85 298.63,518.78 297.27,518.58 295.94,518.25 294.65,517.78 149.76,457.82 148.52,457.23 147.34,456.53 146.24,455.71 145.22,454.78">
        <lane id="h2_h3_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="170.41" width="3.50" shape="299.02,527.56 297.77,527.50 295.58,527.17 293.38,526.63 291.48,525.94 146.41,465.90 144.40,464.96 142.48,463.82 140.66,462.47 139.67,461.56"/>
        <lane id="h2_h3_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="170.41" width="3.50" shape="299.20,524.07 298.11,524.01 296.25,523.74 294.40,523.28 292.75,522.67 147.75,462.67 146.05,461.87 144.42,460.90 142.89,459.76 142.03,458.97"/>
        <lane id="h2_h3_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="170.41" width="3.50" shape="299.37,520.57 298.46,520.52 296.93,520.30 295.43,519.93 294.02,519.41 149.09,459.44 147.70,458.78 146.37,457.99 145.12,457.06 144.39,456.39"/>
    </edge>
    <edge id="h3_h2" from="h3" to="h2" priority="5" shape="145.22,454.78 146.24,455.71 147.34,456.53 148.52,457.23 149.76,457.82 294.65,517.78 295.94,518.25 297.27,518.58 298.63,518.78 300.00,518.85">
        <lane id="h3_h2_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="163.16" width="3.50" shape="151.47,448.64 151.82,448.95 152.20,449.24 152.64,449.50 153.32,449.82 297.99,509.69 298.50,509.87 298.96,509.99 299.49,510.06 299.91,510.08"/>
        <lane id="h3_h2_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="163.16" width="3.50" shape="149.11,451.22 149.59,451.66 150.26,452.16 150.99,452.59 151.89,453.02 296.66,512.93 297.48,513.22 298.29,513.42 299.15,513.55 299.73,513.58"/>
        <lane id="h3_h2_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="163.16" width="3.50" shape="146.75,453.81 147.36,454.36 148.31,455.07 149.34,455.68 150.47,456.22 295.32,516.16 296.45,516.57 297.61,516.86 298.80,517.04 299.55,517.07"/>
    </edge>
    <edge id="h3_h4" from="h3" to="h4" priority="5" shape="145.22,454.78 144.29,453.76 143.47,452.66 142.77,451.48 142.18,450.24 82.22,305.35 81.75,304.06 81.42,302.73 81.22,301.37 81.15,300.00">
        <lane id="h3_h4_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="170.41" width="3.50" shape="138.43,460.32 137.53,459.34 136.18,457.52 135.04,455.60 134.18,453.80 74.13,308.69 73.37,306.62 72.83,304.42 72.50,302.23 72.44,300.96"/>
        <lane id="h3_h4_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="170.41" width="3.50" shape="141.01,457.96 140.24,457.11 139.10,455.58 138.13,453.95 137.38,452.37 77.37,307.36 76.72,305.60 76.26,303.75 75.99,301.89 75.93,300.79"/>
        <lane id="h3_h4_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="170.41" width="3.50" shape="143.60,455.60 142.94,454.88 142.01,453.63 141.22,452.30 140.58,450.95 80.60,306.02 80.07,304.57 79.70,303.07 79.48,301.54 79.43,300.61"/>
    </edge>
    <edge id="h4_h3" from="h4" to="h3" priority="5" shape="81.15,300.00 81.22,301.37 81.42,302.73 81.75,304.06 82.22,305.35 142.18,450.24 142.77,451.48 143.47,452.66 144.29,453.76 145.22,454.78">
        <lane id="h4_h3_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="163.16" width="3.50" shape="89.92,300.09 89.94,300.51 90.01,301.04 90.13,301.50 90.38,302.18 150.26,446.89 150.50,447.36 150.76,447.80 151.05,448.18 151.36,448.53"/>
        <lane id="h4_h3_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="163.16" width="3.50" shape="86.42,300.26 86.45,300.85 86.58,301.71 86.78,302.52 87.11,303.45 147.03,448.23 147.41,449.01 147.84,449.74 148.34,450.41 148.77,450.88"/>
        <lane id="h4_h3_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="163.16" width="3.50" shape="82.92,300.44 82.96,301.20 83.14,302.39 83.43,303.55 83.85,304.72 143.80,449.57 144.32,450.66 144.93,451.69 145.64,452.64 146.19,453.24"/>
    </edge>
    <edge id="h4_h5" from="h4" to="h5" priority="5" shape="81.15,300.00 81.22,298.63 81.42,297.27 81.75,295.94 82.22,294.65 142.18,149.76 142.77,148.52 143.47,147.34 144.29,146.24 145.22,145.22">
        <lane id="h4_h5_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="170.41" width="3.50" shape="72.44,299.02 72.50,297.77 72.83,295.58 73.37,293.38 74.06,291.48 134.10,146.41 135.04,144.40 136.18,142.48 137.53,140.66 138.44,139.67"/>
        <lane id="h4_h5_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="170.41" width="3.50" shape="75.93,299.20 75.99,298.11 76.26,296.25 76.72,294.40 77.33,292.75 137.33,147.75 138.13,146.05 139.10,144.42 140.24,142.89 141.03,142.03"/>
        <lane id="h4_h5_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="170.41" width="3.50" shape="79.43,299.37 79.48,298.46 79.70,296.93 80.07,295.43 80.59,294.02 140.56,149.09 141.22,147.70 142.01,146.37 142.94,145.12 143.61,144.39"/>
    </edge>
    <edge id="h5_h4" from="h5" to="h4" priority="5" shape="145.22,145.22 144.29,146.24 143.47,147.34 142.77,148.52 142.18,149.76 82.22,294.65 81.75,295.94 81.42,297.27 81.22,298.63 81.15,300.00">
        <lane id="h5_h4_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="163.16" width="3.50" shape="151.36,151.47 151.05,151.82 150.76,152.20 150.50,152.64 150.18,153.32 90.31,297.99 90.13,298.50 90.01,298.96 89.94,299.49 89.92,299.91"/>
        <lane id="h5_h4_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="163.16" width="3.50" shape="148.78,149.11 148.34,149.59 147.84,150.26 147.41,150.99 146.98,151.89 87.07,296.66 86.78,297.48 86.58,298.29 86.45,299.15 86.42,299.73"/>
        <lane id="h5_h4_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="163.16" width="3.50" shape="146.19,146.75 145.64,147.36 144.93,148.31 144.32,149.34 143.78,150.47 83.84,295.32 83.43,296.45 83.14,297.61 82.96,298.80 82.93,299.55"/>
    </edge>
    <edge id="h5_h6" from="h5" to="h6" priority="5" shape="145.22,145.22 146.24,144.29 147.34,143.47 148.52,142.77 149.76,142.18 294.65,82.22 295.94,81.75 297.27,81.42 298.63,81.22 300.00,81.15">
        <lane id="h5_h6_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="170.41" width="3.50" shape="139.68,138.43 140.66,137.53 142.48,136.18 144.40,135.04 146.20,134.18 291.31,74.13 293.38,73.37 295.58,72.83 297.77,72.50 299.04,72.44"/>
        <lane id="h5_h6_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="170.41" width="3.50" shape="142.04,141.01 142.89,140.24 144.42,139.10 146.05,138.13 147.63,137.38 292.64,77.37 294.40,76.72 296.25,76.26 298.11,75.99 299.21,75.93"/>
        <lane id="h5_h6_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="170.41" width="3.50" shape="144.40,143.60 145.12,142.94 146.37,142.01 147.70,141.22 149.05,140.58 293.98,80.60 295.43,80.07 296.93,79.70 298.46,79.48 299.39,79.43"/>
    </edge>
    <edge id="h6_h5" from="h6" to="h5" priority="5" shape="300.00,81.15 298.63,81.22 297.27,81.42 295.94,81.75 294.65,82.22 149.76,142.18 148.52,142.77 147.34,143.47 146.24,144.29 145.22,145.22">
        <lane id="h6_h5_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="163.16" width="3.50" shape="299.91,89.92 299.49,89.94 298.96,90.01 298.50,90.13 297.82,90.38 153.11,150.26 152.64,150.50 152.20,150.76 151.82,151.05 151.47,151.36"/>
        <lane id="h6_h5_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="163.16" width="3.50" shape="299.74,86.42 299.15,86.45 298.29,86.58 297.48,86.78 296.55,87.11 151.77,147.03 150.99,147.41 150.26,147.84 149.59,148.34 149.12,148.77"/>
        <lane id="h6_h5_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="163.16" width="3.50" shape="299.56,82.92 298.80,82.96 297.61,83.14 296.45,83.43 295.28,83.85 150.43,143.80 149.34,144.32 148.31,144.93 147.36,145.64 146.76,146.19"/>
    </edge>
    <edge id="h6_h7" from="h6" to="h7" priority="5" shape="300.00,81.15 301.37,81.22 302.73,81.42 304.06,81.75 305.35,82.22 455.60,144.40">
        <lane id="h6_h7_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="156.00" width="3.50" shape="300.98,72.44 302.23,72.50 304.42,72.83 306.62,73.37 308.52,74.06 446.61,131.21"/>
        <lane id="h6_h7_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="156.00" width="3.50" shape="300.80,75.93 301.89,75.99 303.75,76.26 305.60,76.72 307.25,77.33 445.27,134.44"/>
        <lane id="h6_h7_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="156.00" width="3.50" shape="300.63,79.43 301.54,79.48 303.07,79.70 304.57,80.07 305.98,80.59 443.93,137.68"/>
    </edge>
    <edge id="h7_h0" from="h7" to="h0" priority="5">
        <lane id="h7_h0_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="132.17" width="3.50" shape="472.44,162.20 522.98,284.32"/>
        <lane id="h7_h0_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="132.17" width="3.50" shape="469.20,163.54 519.75,285.66"/>
        <lane id="h7_h0_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="132.17" width="3.50" shape="465.97,164.88 516.51,287.00"/>
    </edge>
    <edge id="h7_h6" from="h7" to="h6" priority="5" shape="455.60,144.40 305.35,82.22 304.06,81.75 302.73,81.42 301.37,81.22 300.00,81.15">
        <lane id="h7_h6_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="152.42" width="3.50" shape="439.92,147.38 302.01,90.31 301.50,90.13 301.04,90.01 300.51,89.94 300.09,89.92"/>
        <lane id="h7_h6_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="152.42" width="3.50" shape="441.25,144.14 303.34,87.07 302.52,86.78 301.71,86.58 300.85,86.45 300.27,86.42"/>
        <lane id="h7_h6_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="152.42" width="3.50" shape="442.59,140.91 304.68,83.84 303.55,83.43 302.39,83.14 301.20,82.96 300.45,82.93"/>
    </edge>

    <tlLogic id="g11" type="static" programID="0" offset="0">
        <phase duration="36" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="g00" type="priority" x="600.00" y="220.00" incLanes="g01_g00_0 g01_g00_1 g10_g00_0 g10_g00_1 :g00_w1_0 :g00_w2_0" intLanes=":g00_0_0 :g00_1_0 :g00_4_0 :g00_5_0 :g00_c0_0 :g00_c1_0" shape="594.50,234.50 605.50,234.50 605.75,231.75 606.50,229.50 607.75,227.75 609.50,226.50 611.75,225.75 614.50,225.50 614.50,214.50 608.21,214.32 602.68,213.79 597.91,212.91 593.89,211.67 590.64,210.08 588.14,208.14 585.66,210.61 588.36,213.73 590.57,217.19 592.29,221.00 593.52,225.16 594.25,229.66" radius="9.00">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="100000" foes="111000" cont="0"/>
        <request index="2" response="010000" foes="110000" cont="1"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000011" foes="000111" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="g01" type="priority" x="600.00" y="300.00" incLanes="g02_g01_0 g02_g01_1 g11_g01_0 g11_g01_1 g00_g01_0 g00_g01_1 h0_g01_0 :g01_w1_0 :g01_w2_0 :g01_w3_0" intLanes=":g01_0_0 :g01_1_0 :g01_2_0 :g01_12_0 :g01_4_0 :g01_13_0 :g01_6_0 :g01_7_0 :g01_8_0 :g01_14_0 :g01_10_0 :g01_15_0 :g01_c0_0 :g01_c1_0 :g01_c2_0" shape="594.50,314.50 605.50,314.50 605.75,311.75 606.50,309.50 607.75,307.75 609.50,306.50 611.75,305.75 614.50,305.50 614.50,294.50 611.75,294.25 609.50,293.50 607.75,292.25 606.50,290.50 605.75,288.25 605.50,285.50 594.50,285.50 594.23,288.66 593.43,291.19 592.09,293.08 590.21,294.34 587.79,294.97 584.84,294.97 585.54,304.96 588.28,304.98 590.52,305.62 592.26,306.90 593.50,308.80 594.25,311.34" radius="9.00">
        <request index="0"  response="000000000010000" foes="001000100010000" cont="0"/>
        <request index="1"  response="000111000110000" foes="101111100110000" cont="0"/>
        <request index="2"  response="010110011110000" foes="011110011110000" cont="0"/>
        <request index="3"  response="001000000000000" foes="011100010000000" cont="1"/>
        <request index="4"  response="000000000000000" foes="010100110000111" cont="0"/>
        <request index="5"  response="100011000000000" foes="110011110000110" cont="1"/>
        <request index="6"  response="010010000000000" foes="110010000000100" cont="0"/>
        <request index="7"  response="000110000111000" foes="101110000111100" cont="0"/>
        <request index="8"  response="000110000110011" foes="100110000110011" cont="0"/>
        <request index="9"  response="100000000000000" foes="100000000100010" cont="1"/>
        <request index="10" response="000000000000000" foes="010000111100110" cont="0"/>
        <request index="11" response="001000000011000" foes="001000110011110" cont="1"/>
        <request index="12" response="000000010000111" foes="000100010001111" cont="0"/>
        <request index="13" response="000010000111000" foes="000010001111100" cont="0"/>
        <request index="14" response="000000111000010" foes="000001111100010" cont="0"/>
    </junction>
    <junction id="g02" type="priority" x="600.00" y="380.00" incLanes="g12_g02_0 g12_g02_1 g01_g02_0 g01_g02_1 h1_g02_0 :g02_w1_0 :g02_w2_0" intLanes=":g02_0_0 :g02_1_0 :g02_4_0 :g02_3_0 :g02_c0_0 :g02_c1_0" shape="614.50,385.50 614.50,374.50 611.75,374.25 609.50,373.50 607.75,372.25 606.50,370.50 605.75,368.25 605.50,365.50 594.50,365.50 594.47,371.07 594.21,375.35 593.46,378.84 591.96,382.02 589.44,385.38 585.66,389.39 588.14,391.86 590.64,389.92 593.89,388.33 597.91,387.09 602.68,386.21 608.21,385.68" radius="9.00">
        <request index="0" response="101100" foes="111100" cont="0"/>
        <request index="1" response="011000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100001" cont="1"/>
        <request index="3" response="010000" foes="010011" cont="0"/>
        <request index="4" response="000001" foes="001011" cont="0"/>
        <request index="5" response="000010" foes="000111" cont="0"/>
    </junction>
    <junction id="g10" type="priority" x="680.00" y="220.00" incLanes="g11_g10_0 g11_g10_1 g20_g10_0 g20_g10_1 g00_g10_0 g00_g10_1 :g10_w1_0 :g10_w2_0 :g10_w0_0" intLanes=":g10_0_0 :g10_1_0 :g10_6_0 :g10_3_0 :g10_4_0 :g10_7_0 :g10_c0_0 :g10_c1_0 :g10_c2_0" shape="674.50,234.50 685.50,234.50 685.75,231.75 686.50,229.50 687.75,227.75 689.50,226.50 691.75,225.75 694.50,225.50 694.50,214.50 665.50,214.50 665.50,225.50 668.25,225.75 670.50,226.50 672.25,227.75 673.50,229.50 674.25,231.75" radius="9.00">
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
    <junction id="g11" type="traffic_light" x="680.00" y="300.00" incLanes="g12_g11_0 g12_g11_1 g21_g11_0 g21_g11_1 g10_g11_0 g10_g11_1 g01_g11_0 g01_g11_1 :g11_w1_0 :g11_w2_0 :g11_w3_0 :g11_w0_0" intLanes=":g11_12_0 :g11_1_0 :g11_13_0 :g11_14_0 :g11_4_0 :g11_15_0 :g11_16_0 :g11_7_0 :g11_17_0 :g11_18_0 :g11_10_0 :g11_19_0 :g11_c0_0 :g11_c1_0 :g11_c2_0 :g11_c3_0" shape="674.50,314.50 685.50,314.50 685.75,311.75 686.50,309.50 687.75,307.75 689.50,306.50 691.75,305.75 694.50,305.50 694.50,294.50 691.75,294.25 689.50,293.50 687.75,292.25 686.50,290.50 685.75,288.25 685.50,285.50 674.50,285.50 674.25,288.25 673.50,290.50 672.25,292.25 670.50,293.50 668.25,294.25 665.50,294.50 665.50,305.50 668.25,305.75 670.50,306.50 672.25,307.75 673.50,309.50 674.25,311.75" radius="9.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="g12" type="priority" x="680.00" y="380.00" incLanes="g22_g12_0 g22_g12_1 g11_g12_0 g11_g12_1 g02_g12_0 g02_g12_1 :g12_w1_0 :g12_w2_0 :g12_w0_0" intLanes=":g12_0_0 :g12_6_0 :g12_2_0 :g12_3_0 :g12_7_0 :g12_5_0 :g12_c0_0 :g12_c1_0 :g12_c2_0" shape="694.50,385.50 694.50,374.50 691.75,374.25 689.50,373.50 687.75,372.25 686.50,370.50 685.75,368.25 685.50,365.50 674.50,365.50 674.25,368.25 673.50,370.50 672.25,372.25 670.50,373.50 668.25,374.25 665.50,374.50 665.50,385.50" radius="9.00">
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
    <junction id="g20" type="priority" x="755.90" y="224.10" incLanes="g21_g20_0 g21_g20_1 g10_g20_0 g10_g20_1 :g20_w1_0" intLanes=":g20_0_0 :g20_1_0 :g20_c0_0" shape="751.99,228.01 760.49,221.03 759.98,220.42 759.79,220.21 759.58,220.02 759.33,219.80 758.97,219.51" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="g21" type="priority" x="760.00" y="300.00" incLanes="g22_g21_0 g22_g21_1 g20_g21_0 g20_g21_1 g11_g21_0 g11_g21_1 :g21_w1_0 :g21_w2_0 :g21_w0_0" intLanes=":g21_6_0 :g21_1_0 :g21_2_0 :g21_7_0 :g21_4_0 :g21_5_0 :g21_c0_0 :g21_c1_0 :g21_c2_0" shape="754.50,314.50 765.50,314.50 765.50,285.50 754.50,285.50 754.25,288.25 753.50,290.50 752.25,292.25 750.50,293.50 748.25,294.25 745.50,294.50 745.50,305.50 748.25,305.75 750.50,306.50 752.25,307.75 753.50,309.50 754.25,311.75" radius="9.00">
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
    <junction id="g22" type="priority" x="755.90" y="375.90" incLanes="g21_g22_0 g21_g22_1 g12_g22_0 g12_g22_1 :g22_w1_0" intLanes=":g22_0_0 :g22_1_0 :g22_c0_0" shape="760.49,378.97 751.99,371.99 758.97,380.49 759.58,379.98 759.79,379.79 759.98,379.58 760.20,379.33" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="h0" type="priority" x="520.00" y="300.00" incLanes="g01_h0_0 h7_h0_0 h7_h0_1 h7_h0_2 h1_h0_0 h1_h0_1 h1_h0_2" intLanes=":h0_0_0 :h0_1_0 :h0_1_1 :h0_3_0 :h0_4_0 :h0_4_1 :h0_4_2 :h0_7_0 :h0_7_1 :h0_10_0" shape="539.17,305.43 538.47,294.64 535.60,294.58 532.95,293.81 530.52,292.34 528.32,290.15 526.35,287.26 524.60,283.65 505.19,291.68 506.52,295.05 507.31,297.70 507.58,300.00 507.31,302.30 506.52,304.95 505.19,308.32 524.60,316.35 526.37,312.74 528.40,309.86 530.70,307.68 533.26,306.22 536.09,305.47" radius="9.00">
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
    <junction id="h1" type="priority" x="455.60" y="455.60" incLanes="h0_h1_0 h0_h1_1 h0_h1_2 h2_h1_0 h2_h1_1 h2_h1_2" intLanes=":h1_0_0 :h1_1_0 :h1_1_1 :h1_1_2 :h1_4_0 :h1_4_1 :h1_4_2 :h1_7_0" shape="480.26,447.19 479.13,443.88 476.62,444.53 474.78,444.57 473.60,443.98 473.09,442.76 473.24,440.93 474.05,438.47 454.65,430.44 452.25,435.76 449.79,440.33 447.26,444.14 444.65,447.19 441.98,449.48 439.25,451.00 447.28,470.41 454.87,466.46 459.87,462.41 463.60,458.35 467.37,454.39 472.48,450.64" radius="9.00">
        <request index="0" response="00000000" foes="10000000" cont="0"/>
        <request index="1" response="00000000" foes="10000000" cont="0"/>
        <request index="2" response="00000000" foes="10000000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="00000000" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00000000" cont="0"/>
        <request index="7" response="00001111" foes="00001111" cont="0"/>
    </junction>
    <junction id="h2" type="priority" x="300.00" y="518.85" incLanes="h1_h2_0 h1_h2_1 h1_h2_2 h3_h2_0 h3_h2_1 h3_h2_2" intLanes=":h2_0_0 :h2_0_1 :h2_0_2 :h2_3_0 :h2_3_1 :h2_3_2" shape="301.05,529.31 300.00,508.34 298.93,529.31 299.71,529.35 299.99,529.35 300.26,529.35 300.60,529.33" radius="9.00">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="h3" type="priority" x="145.22" y="454.78" incLanes="h2_h3_0 h2_h3_1 h2_h3_2 h4_h3_0 h4_h3_1 h4_h3_2" intLanes=":h3_0_0 :h3_0_1 :h3_0_2 :h3_3_0 :h3_3_1 :h3_3_2" shape="138.49,462.85 152.65,447.35 137.13,461.50 137.61,462.02 137.79,462.20 137.97,462.37 138.19,462.58" radius="9.00">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="h4" type="priority" x="81.15" y="300.00" incLanes="h3_h4_0 h3_h4_1 h3_h4_2 h5_h4_0 h5_h4_1 h5_h4_2" intLanes=":h4_0_0 :h4_0_1 :h4_0_2 :h4_3_0 :h4_3_1 :h4_3_2" shape="70.69,301.05 91.66,300.00 70.69,298.93 70.65,299.71 70.65,299.99 70.65,300.26 70.67,300.60" radius="9.00">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="h5" type="priority" x="145.22" y="145.22" incLanes="h6_h5_0 h6_h5_1 h6_h5_2 h4_h5_0 h4_h5_1 h4_h5_2" intLanes=":h5_0_0 :h5_0_1 :h5_0_2 :h5_3_0 :h5_3_1 :h5_3_2" shape="152.65,152.65 138.50,137.13 137.98,137.61 137.80,137.79 137.63,137.97 137.42,138.19 137.15,138.49" radius="9.00">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="h6" type="priority" x="300.00" y="81.15" incLanes="h7_h6_0 h7_h6_1 h7_h6_2 h5_h6_0 h5_h6_1 h5_h6_2" intLanes=":h6_0_0 :h6_0_1 :h6_0_2 :h6_3_0 :h6_3_1 :h6_3_2" shape="300.00,91.66 301.07,70.69 300.29,70.65 300.01,70.65 299.74,70.65 299.40,70.67 298.95,70.69" radius="9.00">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="h7" type="priority" x="455.60" y="144.40" incLanes="h0_h7_0 h0_h7_1 h0_h7_2 g00_h7_0 h6_h7_0 h6_h7_1 h6_h7_2" intLanes=":h7_0_0 :h7_0_1 :h7_0_2 :h7_3_0 :h7_4_0 :h7_4_1 :h7_4_2 :h7_7_0 :h7_7_1 :h7_7_2" shape="454.65,169.56 474.05,161.53 473.24,159.07 473.09,157.24 473.60,156.02 474.78,155.43 476.62,155.47 479.13,156.12 480.26,152.81 472.48,149.36 467.37,145.61 463.60,141.65 459.87,137.59 454.87,133.54 447.28,129.59 439.25,149.00 441.98,150.52 444.65,152.81 447.26,155.86 449.79,159.67 452.25,164.24" radius="9.00">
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

    <junction id=":g00_4_0" type="internal" x="602.32" y="230.50" incLanes=":g00_2_0" intLanes=":g00_c0_0 :g00_c1_0"/>
    <junction id=":g00_5_0" type="internal" x="611.06" y="221.39" incLanes=":g00_3_0 g01_g00_1" intLanes=":g00_0_0 :g00_1_0 :g00_c1_0"/>
    <junction id=":g01_12_0" type="internal" x="602.32" y="310.50" incLanes=":g01_3_0" intLanes=":g01_7_0 :g01_11_0 :g01_c0_0 :g01_c1_0"/>
    <junction id=":g01_13_0" type="internal" x="607.55" y="300.76" incLanes=":g01_5_0 h0_g01_0" intLanes=":g01_1_0 :g01_2_0 :g01_7_0 :g01_8_0 :g01_9_0 :g01_10_0 :g01_c1_0 :g01_c2_0"/>
    <junction id=":g01_14_0" type="internal" x="597.64" y="289.50" incLanes=":g01_9_0" intLanes=":g01_1_0 :g01_5_0 :g01_c2_0"/>
    <junction id=":g01_15_0" type="internal" x="594.37" y="299.87" incLanes=":g01_11_0 g11_g01_1" intLanes=":g01_1_0 :g01_2_0 :g01_3_0 :g01_4_0 :g01_7_0 :g01_8_0 :g01_c0_0"/>
    <junction id=":g02_4_0" type="internal" x="597.83" y="369.50" incLanes=":g02_2_0" intLanes=":g02_0_0 :g02_c1_0"/>
    <junction id=":g10_6_0" type="internal" x="682.32" y="230.50" incLanes=":g10_2_0" intLanes=":g10_5_0 :g10_c0_0 :g10_c1_0"/>
    <junction id=":g10_7_0" type="internal" x="671.51" y="219.11" incLanes=":g10_5_0 g20_g10_1" intLanes=":g10_1_0 :g10_2_0 :g10_3_0 :g10_c0_0 :g10_c2_0"/>
    <junction id=":g11_12_0" type="internal" x="669.50" y="302.32" incLanes=":g11_0_0" intLanes=":g11_4_0 :g11_8_0 :g11_c0_0 :g11_c3_0"/>
    <junction id=":g11_13_0" type="internal" x="679.11" y="308.49" incLanes=":g11_2_0 g10_g11_1" intLanes=":g11_4_0 :g11_5_0 :g11_6_0 :g11_7_0 :g11_10_0 :g11_11_0 :g11_c0_0 :g11_c1_0"/>
    <junction id=":g11_14_0" type="internal" x="682.32" y="310.50" incLanes=":g11_3_0" intLanes=":g11_7_0 :g11_11_0 :g11_c0_0 :g11_c1_0"/>
    <junction id=":g11_15_0" type="internal" x="688.49" y="300.89" incLanes=":g11_5_0 g01_g11_1" intLanes=":g11_1_0 :g11_2_0 :g11_7_0 :g11_8_0 :g11_9_0 :g11_10_0 :g11_c1_0 :g11_c2_0"/>
    <junction id=":g11_16_0" type="internal" x="690.50" y="297.68" incLanes=":g11_6_0" intLanes=":g11_2_0 :g11_10_0 :g11_c1_0 :g11_c2_0"/>
    <junction id=":g11_17_0" type="internal" x="680.89" y="291.51" incLanes=":g11_8_0 g12_g11_1" intLanes=":g11_0_0 :g11_1_0 :g11_4_0 :g11_5_0 :g11_10_0 :g11_11_0 :g11_c2_0 :g11_c3_0"/>
    <junction id=":g11_18_0" type="internal" x="677.68" y="289.50" incLanes=":g11_9_0" intLanes=":g11_1_0 :g11_5_0 :g11_c2_0 :g11_c3_0"/>
    <junction id=":g11_19_0" type="internal" x="671.51" y="299.11" incLanes=":g11_11_0 g21_g11_1" intLanes=":g11_1_0 :g11_2_0 :g11_3_0 :g11_4_0 :g11_7_0 :g11_8_0 :g11_c0_0 :g11_c3_0"/>
    <junction id=":g12_6_0" type="internal" x="688.49" y="380.89" incLanes=":g12_1_0 g02_g12_1" intLanes=":g12_3_0 :g12_4_0 :g12_5_0 :g12_c0_0 :g12_c1_0"/>
    <junction id=":g12_7_0" type="internal" x="677.68" y="369.50" incLanes=":g12_4_0" intLanes=":g12_1_0 :g12_c1_0 :g12_c2_0"/>
    <junction id=":g21_6_0" type="internal" x="749.50" y="302.32" incLanes=":g21_0_0" intLanes=":g21_3_0 :g21_c0_0 :g21_c2_0"/>
    <junction id=":g21_7_0" type="internal" x="760.89" y="291.51" incLanes=":g21_3_0 g22_g21_1" intLanes=":g21_0_0 :g21_1_0 :g21_5_0 :g21_c1_0 :g21_c2_0"/>
    <junction id=":h0_10_0" type="internal" x="515.66" y="307.78" incLanes=":h0_9_0 h7_h0_0 h7_h0_1 h7_h0_2" intLanes=":h0_1_0 :h0_1_1 :h0_3_0 :h0_4_0 :h0_4_1 :h0_4_2"/>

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
    <connection from="g10_g20" to="g20_g21" fromLane="1" toLane="1" via=":g20_1_0" dir="s" state="M"/>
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
    <connection from="g12_g22" to="g22_g21" fromLane="1" toLane="1" via=":g22_1_0" dir="s" state="M"/>
    <connection from="g20_g10" to="g10_g11" fromLane="1" toLane="1" via=":g10_2_0" dir="r" state="m"/>
    <connection from="g20_g10" to="g10_g00" fromLane="1" toLane="1" via=":g10_3_0" dir="s" state="M"/>
    <connection from="g20_g21" to="g21_g22" fromLane="1" toLane="1" via=":g21_2_0" dir="s" state="M"/>
    <connection from="g20_g21" to="g21_g11" fromLane="1" toLane="1" via=":g21_3_0" dir="l" state="m"/>
    <connection from="g21_g11" to="g11_g12" fromLane="1" toLane="1" via=":g11_3_0" tl="g11" linkIndex="3" dir="r" state="o"/>
    <connection from="g21_g11" to="g11_g01" fromLane="1" toLane="1" via=":g11_4_0" tl="g11" linkIndex="4" dir="s" state="o"/>
    <connection from="g21_g11" to="g11_g10" fromLane="1" toLane="1" via=":g11_5_0" tl="g11" linkIndex="5" dir="l" state="o"/>
    <connection from="g21_g20" to="g20_g10" fromLane="1" toLane="1" via=":g20_0_0" dir="s" state="M"/>
    <connection from="g21_g22" to="g22_g12" fromLane="1" toLane="1" via=":g22_0_0" dir="s" state="M"/>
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
    <connection from="h1_h2" to="h2_h3" fromLane="0" toLane="0" via=":h2_0_0" dir="s" state="M"/>
    <connection from="h1_h2" to="h2_h3" fromLane="1" toLane="1" via=":h2_0_1" dir="s" state="M"/>
    <connection from="h1_h2" to="h2_h3" fromLane="2" toLane="2" via=":h2_0_2" dir="s" state="M"/>
    <connection from="h2_h1" to="h1_h0" fromLane="0" toLane="0" via=":h1_4_0" dir="r" state="M"/>
    <connection from="h2_h1" to="h1_h0" fromLane="1" toLane="1" via=":h1_4_1" dir="r" state="M"/>
    <connection from="h2_h1" to="h1_h0" fromLane="1" toLane="2" via=":h1_4_2" dir="r" state="M"/>
    <connection from="h2_h1" to="h1_g02" fromLane="2" toLane="0" via=":h1_7_0" dir="s" state="m"/>
    <connection from="h2_h3" to="h3_h4" fromLane="0" toLane="0" via=":h3_0_0" dir="s" state="M"/>
    <connection from="h2_h3" to="h3_h4" fromLane="1" toLane="1" via=":h3_0_1" dir="s" state="M"/>
    <connection from="h2_h3" to="h3_h4" fromLane="2" toLane="2" via=":h3_0_2" dir="s" state="M"/>
    <connection from="h3_h2" to="h2_h1" fromLane="0" toLane="0" via=":h2_3_0" dir="s" state="M"/>
    <connection from="h3_h2" to="h2_h1" fromLane="1" toLane="1" via=":h2_3_1" dir="s" state="M"/>
    <connection from="h3_h2" to="h2_h1" fromLane="2" toLane="2" via=":h2_3_2" dir="s" state="M"/>
    <connection from="h3_h4" to="h4_h5" fromLane="0" toLane="0" via=":h4_0_0" dir="s" state="M"/>
    <connection from="h3_h4" to="h4_h5" fromLane="1" toLane="1" via=":h4_0_1" dir="s" state="M"/>
    <connection from="h3_h4" to="h4_h5" fromLane="2" toLane="2" via=":h4_0_2" dir="s" state="M"/>
    <connection from="h4_h3" to="h3_h2" fromLane="0" toLane="0" via=":h3_3_0" dir="s" state="M"/>
    <connection from="h4_h3" to="h3_h2" fromLane="1" toLane="1" via=":h3_3_1" dir="s" state="M"/>
    <connection from="h4_h3" to="h3_h2" fromLane="2" toLane="2" via=":h3_3_2" dir="s" state="M"/>
    <connection from="h4_h5" to="h5_h6" fromLane="0" toLane="0" via=":h5_3_0" dir="s" state="M"/>
    <connection from="h4_h5" to="h5_h6" fromLane="1" toLane="1" via=":h5_3_1" dir="s" state="M"/>
    <connection from="h4_h5" to="h5_h6" fromLane="2" toLane="2" via=":h5_3_2" dir="s" state="M"/>
    <connection from="h5_h4" to="h4_h3" fromLane="0" toLane="0" via=":h4_3_0" dir="s" state="M"/>
    <connection from="h5_h4" to="h4_h3" fromLane="1" toLane="1" via=":h4_3_1" dir="s" state="M"/>
    <connection from="h5_h4" to="h4_h3" fromLane="2" toLane="2" via=":h4_3_2" dir="s" state="M"/>
    <connection from="h5_h6" to="h6_h7" fromLane="0" toLane="0" via=":h6_3_0" dir="s" state="M"/>
    <connection from="h5_h6" to="h6_h7" fromLane="1" toLane="1" via=":h6_3_1" dir="s" state="M"/>
    <connection from="h5_h6" to="h6_h7" fromLane="2" toLane="2" via=":h6_3_2" dir="s" state="M"/>
    <connection from="h6_h5" to="h5_h4" fromLane="0" toLane="0" via=":h5_0_0" dir="s" state="M"/>
    <connection from="h6_h5" to="h5_h4" fromLane="1" toLane="1" via=":h5_0_1" dir="s" state="M"/>
    <connection from="h6_h5" to="h5_h4" fromLane="2" toLane="2" via=":h5_0_2" dir="s" state="M"/>
    <connection from="h6_h7" to="h7_h0" fromLane="0" toLane="0" via=":h7_7_0" dir="l" state="M"/>
    <connection from="h6_h7" to="h7_h0" fromLane="1" toLane="1" via=":h7_7_1" dir="l" state="M"/>
    <connection from="h6_h7" to="h7_h0" fromLane="2" toLane="2" via=":h7_7_2" dir="l" state="M"/>
    <connection from="h7_h0" to="h0_g01" fromLane="0" toLane="0" via=":h0_3_0" dir="r" state="M"/>
    <connection from="h7_h0" to="h0_h1" fromLane="0" toLane="0" via=":h0_4_0" dir="l" state="M"/>
    <connection from="h7_h0" to="h0_h1" fromLane="1" toLane="1" via=":h0_4_1" dir="l" state="M"/>
    <connection from="h7_h0" to="h0_h1" fromLane="2" toLane="2" via=":h0_4_2" dir="l" state="M"/>
    <connection from="h7_h6" to="h6_h5" fromLane="0" toLane="0" via=":h6_0_0" dir="s" state="M"/>
    <connection from="h7_h6" to="h6_h5" fromLane="1" toLane="1" via=":h6_0_1" dir="s" state="M"/>
    <connection from="h7_h6" to="h6_h5" fromLane="2" toLane="2" via=":h6_0_2" dir="s" state="M"/>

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
    <connection from=":g20_0" to="g20_g10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g20_1" to="g20_g21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g21_0" to="g21_g11" fromLane="0" toLane="1" via=":g21_6_0" dir="r" state="m"/>
    <connection from=":g21_6" to="g21_g11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g21_1" to="g21_g20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g21_2" to="g21_g22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g21_3" to="g21_g11" fromLane="0" toLane="1" via=":g21_7_0" dir="l" state="m"/>
    <connection from=":g21_7" to="g21_g11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":g21_4" to="g21_g20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":g21_5" to="g21_g22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g22_0" to="g22_g12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g22_1" to="g22_g21" fromLane="0" toLane="1" dir="s" state="M"/>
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
    <connection from=":h2_0" to="h2_h3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2_0" to="h2_h3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h2_0" to="h2_h3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":h2_3" to="h2_h1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h2_3" to="h2_h1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h2_3" to="h2_h1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":h3_0" to="h3_h4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h3_0" to="h3_h4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h3_0" to="h3_h4" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":h3_3" to="h3_h2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h3_3" to="h3_h2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h3_3" to="h3_h2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":h4_0" to="h4_h5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h4_0" to="h4_h5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h4_0" to="h4_h5" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":h4_3" to="h4_h3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h4_3" to="h4_h3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h4_3" to="h4_h3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":h5_0" to="h5_h4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h5_0" to="h5_h4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h5_0" to="h5_h4" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":h5_3" to="h5_h6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h5_3" to="h5_h6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h5_3" to="h5_h6" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":h6_0" to="h6_h5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h6_0" to="h6_h5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h6_0" to="h6_h5" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":h6_3" to="h6_h7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h6_3" to="h6_h7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":h6_3" to="h6_h7" fromLane="2" toLane="2" dir="s" state="M"/>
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
