<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="80.00,80.00,760.00,520.00" origBoundary="80.00,80.00,760.00,520.00" projParameter="!"/>

    <edge id=":g00_0" function="internal">
        <lane id=":g00_0_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="24.50" width="3.50" shape="598.25,232.50 597.63,226.73 595.77,221.18 592.66,215.87 588.31,210.79"/>
    </edge>
    <edge id=":g00_1" function="internal">
        <lane id=":g00_1_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="598.25,232.50 599.14,226.27 601.81,221.81 606.27,219.14 612.50,218.25"/>
    </edge>
    <edge id=":g00_2" function="internal">
        <lane id=":g00_2_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="612.50,221.75 607.80,222.42 604.44,224.44 602.42,227.80 602.32,228.50"/>
    </edge>
    <edge id=":g00_3" function="internal">
        <lane id=":g00_3_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="2.87" width="3.50" shape="612.50,221.75 609.67,221.29"/>
    </edge>
    <edge id=":g00_4" function="internal">
        <lane id=":g00_4_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="602.32,228.50 601.75,232.50"/>
    </edge>
    <edge id=":g00_5" function="internal">
        <lane id=":g00_5_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="24.19" width="3.50" shape="609.67,221.29 605.00,220.53 597.98,217.59 592.18,213.99 588.31,210.79"/>
    </edge>
    <edge id=":g00_c0" function="crossing" crossingEdges="g00_g01 g01_g00">
        <lane id=":g00_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="603.50,230.50 596.50,230.50" outlineShape="603.50,232.50 596.50,232.50 596.24,228.86 596.16,228.50 604.17,228.50 603.75,229.75"/>
    </edge>
    <edge id=":g00_c1" function="crossing" crossingEdges="g00_g10 g10_g00">
        <lane id=":g00_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="610.50,216.50 610.50,223.50" outlineShape="612.50,216.40 612.50,223.60 609.75,223.75 608.50,224.17 608.50,216.56"/>
    </edge>
    <edge id=":g00_w0" function="walkingarea">
        <lane id=":g00_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="594.50,232.50 596.50,232.50 596.24,228.86 595.45,225.31 594.14,221.86 592.31,218.49 589.96,215.21"/>
    </edge>
    <edge id=":g00_w1" function="walkingarea">
        <lane id=":g00_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="603.50,232.50 605.50,232.50 612.50,225.50 612.50,223.50 609.75,223.75 607.50,224.50 605.75,225.75 604.50,227.50 603.75,229.75"/>
    </edge>
    <edge id=":g00_w2" function="walkingarea">
        <lane id=":g00_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="612.50,216.50 612.50,214.50 593.36,213.01 596.60,215.12 599.71,216.20 603.11,216.58 607.23,216.57"/>
    </edge>
    <edge id=":g01_0" function="internal">
        <lane id=":g01_0_0" index="0" disallow="pedestrian bicycle" speed="8.40" length="16.82" width="3.50" shape="598.25,312.50 597.57,307.95 595.54,304.85 592.15,303.20 587.41,303.02"/>
    </edge>
    <edge id=":g01_1" function="internal">
        <lane id=":g01_1_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="598.25,312.50 598.25,287.50"/>
    </edge>
    <edge id=":g01_2" function="internal">
        <lane id=":g01_2_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="598.25,312.50 599.14,306.27 601.81,301.81 606.27,299.14 612.50,298.25"/>
    </edge>
    <edge id=":g01_3" function="internal">
        <lane id=":g01_3_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="612.50,301.75 607.80,302.42 604.44,304.44 602.42,307.80 602.32,308.50"/>
    </edge>
    <edge id=":g01_4" function="internal">
        <lane id=":g01_4_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="25.13" width="3.50" shape="612.50,301.75 605.06,301.88 598.07,302.20 592.02,302.61 587.41,303.02"/>
    </edge>
    <edge id=":g01_5" function="internal">
        <lane id=":g01_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.30" width="3.50" shape="612.50,301.75 606.27,300.86"/>
    </edge>
    <edge id=":g01_12" function="internal">
        <lane id=":g01_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="602.32,308.50 601.75,312.50"/>
    </edge>
    <edge id=":g01_13" function="internal">
        <lane id=":g01_13_0" index="0" disallow="pedestrian" speed="8.33" length="16.68" width="3.50" shape="606.27,300.86 601.81,298.19 599.14,293.73 598.25,287.50"/>
    </edge>
    <edge id=":g01_6" function="internal">
        <lane id=":g01_6_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="601.75,287.50 602.42,292.20 604.44,295.56 607.80,297.58 612.50,298.25"/>
    </edge>
    <edge id=":g01_7" function="internal">
        <lane id=":g01_7_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="601.75,287.50 601.75,312.50"/>
    </edge>
    <edge id=":g01_8" function="internal">
        <lane id=":g01_8_0" index="0" disallow="pedestrian bicycle" speed="10.59" length="23.60" width="3.50" shape="601.75,287.50 600.85,293.75 598.16,298.42 593.68,301.51 587.41,303.02"/>
    </edge>
    <edge id=":g01_9" function="internal">
        <lane id=":g01_9_0" index="0" disallow="pedestrian bicycle" speed="8.48" length="13.13" width="3.50" shape="586.96,296.94 591.90,296.77 595.43,295.14 597.54,292.05 597.63,291.50"/>
    </edge>
    <edge id=":g01_10" function="internal">
        <lane id=":g01_10_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="25.58" width="3.50" shape="586.96,296.94 591.64,297.35 597.85,297.78 604.99,298.11 612.50,298.25"/>
    </edge>
    <edge id=":g01_11" function="internal">
        <lane id=":g01_11_0" index="0" disallow="pedestrian bicycle" speed="10.67" length="8.90" width="3.50" shape="586.96,296.94 593.43,298.46 595.30,299.72"/>
    </edge>
    <edge id=":g01_14" function="internal">
        <lane id=":g01_14_0" index="0" disallow="pedestrian bicycle" speed="8.48" length="4.05" width="3.50" shape="597.63,291.50 598.25,287.50"/>
    </edge>
    <edge id=":g01_15" function="internal">
        <lane id=":g01_15_0" index="0" disallow="pedestrian bicycle" speed="10.67" length="15.08" width="3.50" shape="595.30,299.72 598.05,301.57 600.83,306.25 601.75,312.50"/>
    </edge>
    <edge id=":g01_c0" function="crossing" crossingEdges="g01_g02 g02_g01">
        <lane id=":g01_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="603.50,310.50 596.50,310.50" outlineShape="603.50,312.50 596.50,312.50 596.25,309.89 595.76,308.50 604.17,308.50 603.75,309.75"/>
    </edge>
    <edge id=":g01_c1" function="crossing" crossingEdges="g01_g11 g11_g01">
        <lane id=":g01_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="610.50,296.50 610.50,303.50" outlineShape="612.50,296.50 612.50,303.50 609.75,303.75 608.50,304.17 608.50,295.83 609.75,296.25"/>
    </edge>
    <edge id=":g01_c2" function="crossing" crossingEdges="g01_g00 g00_g01">
        <lane id=":g01_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="596.50,289.50 603.50,289.50" outlineShape="596.50,287.50 603.50,287.50 603.75,290.25 604.17,291.50 595.72,291.50 596.24,290.11"/>
    </edge>
    <edge id=":g01_w0" function="walkingarea">
        <lane id=":g01_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="594.50,312.50 596.50,312.50 596.25,309.89 595.51,307.80 594.27,306.25 592.54,305.22 590.31,304.73"/>
    </edge>
    <edge id=":g01_w1" function="walkingarea">
        <lane id=":g01_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="603.50,312.50 605.50,312.50 612.50,305.50 612.50,303.50 609.75,303.75 607.50,304.50 605.75,305.75 604.50,307.50 603.75,309.75"/>
    </edge>
    <edge id=":g01_w2" function="walkingarea">
        <lane id=":g01_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="612.50,296.50 612.50,294.50 605.50,287.50 603.50,287.50 603.75,290.25 604.50,292.50 605.75,294.25 607.50,295.50 609.75,296.25"/>
    </edge>
    <edge id=":g01_w3" function="walkingarea">
        <lane id=":g01_w3_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="596.50,287.50 594.50,287.50 590.00,295.24 592.34,294.76 594.16,293.74 595.46,292.19 596.24,290.11"/>
    </edge>
    <edge id=":g02_0" function="internal">
        <lane id=":g02_0_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="612.50,381.75 606.27,380.86 601.81,378.19 599.14,373.73 598.25,367.50"/>
    </edge>
    <edge id=":g02_1" function="internal">
        <lane id=":g02_1_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="601.75,367.50 602.42,372.20 604.44,375.56 607.80,377.58 612.50,378.25"/>
    </edge>
    <edge id=":g02_2" function="internal">
        <lane id=":g02_2_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="20.47" width="3.50" shape="588.31,389.21 592.66,384.13 595.77,378.82 597.63,373.27 597.82,371.50"/>
    </edge>
    <edge id=":g02_3" function="internal">
        <lane id=":g02_3_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="27.25" width="3.50" shape="588.31,389.21 593.94,384.42 599.84,380.99 606.03,378.94 612.50,378.25"/>
    </edge>
    <edge id=":g02_4" function="internal">
        <lane id=":g02_4_0" index="0" disallow="pedestrian bicycle" speed="12.50" length="4.02" width="3.50" shape="597.82,371.50 598.25,367.50"/>
    </edge>
    <edge id=":g02_c0" function="crossing" crossingEdges="g02_g12 g12_g02">
        <lane id=":g02_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="610.50,376.50 610.50,383.50" outlineShape="612.50,376.50 612.50,383.50 608.50,383.65 608.50,375.83 609.75,376.25"/>
    </edge>
    <edge id=":g02_c1" function="crossing" crossingEdges="g02_g01 g01_g02">
        <lane id=":g02_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="596.50,369.50 603.50,369.50" outlineShape="596.50,367.50 603.50,367.50 603.75,370.25 604.17,371.50 596.16,371.50 596.24,371.14"/>
    </edge>
    <edge id=":g02_w0" function="walkingarea">
        <lane id=":g02_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="612.50,385.50 612.50,383.50 607.42,383.69 602.84,384.27 598.76,385.24 595.19,386.59 592.12,388.33"/>
    </edge>
    <edge id=":g02_w1" function="walkingarea">
        <lane id=":g02_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="612.50,376.50 612.50,374.50 605.50,367.50 603.50,367.50 603.75,370.25 604.50,372.50 605.75,374.25 607.50,375.50 609.75,376.25"/>
    </edge>
    <edge id=":g02_w2" function="walkingarea">
        <lane id=":g02_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="596.50,367.50 594.50,367.50 589.96,384.79 592.31,381.51 594.14,378.14 595.45,374.69 596.24,371.14"/>
    </edge>
    <edge id=":g10_0" function="internal">
        <lane id=":g10_0_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="678.25,232.50 677.58,227.80 675.56,224.44 672.20,222.42 667.50,221.75"/>
    </edge>
    <edge id=":g10_1" function="internal">
        <lane id=":g10_1_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="678.25,232.50 679.14,226.27 681.81,221.81 686.27,219.14 692.50,218.25"/>
    </edge>
    <edge id=":g10_2" function="internal">
        <lane id=":g10_2_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="692.50,221.75 687.80,222.42 684.44,224.44 682.42,227.80 682.32,228.50"/>
    </edge>
    <edge id=":g10_3" function="internal">
        <lane id=":g10_3_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="692.50,221.75 667.50,221.75"/>
    </edge>
    <edge id=":g10_6" function="internal">
        <lane id=":g10_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="682.32,228.50 681.75,232.50"/>
    </edge>
    <edge id=":g10_4" function="internal">
        <lane id=":g10_4_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="667.50,218.25 692.50,218.25"/>
    </edge>
    <edge id=":g10_5" function="internal">
        <lane id=":g10_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="667.50,218.25 673.51,219.11"/>
    </edge>
    <edge id=":g10_7" function="internal">
        <lane id=":g10_7_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="673.51,219.11 673.73,219.14 678.19,221.81 680.86,226.27 681.75,232.50"/>
    </edge>
    <edge id=":g10_c0" function="crossing" crossingEdges="g10_g11 g11_g10">
        <lane id=":g10_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="683.50,230.50 676.50,230.50" outlineShape="683.50,232.50 676.50,232.50 676.25,229.75 675.83,228.50 684.17,228.50 683.75,229.75"/>
    </edge>
    <edge id=":g10_c1" function="crossing" crossingEdges="g10_g20 g20_g10">
        <lane id=":g10_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="690.50,216.50 690.50,223.50" outlineShape="692.50,216.40 692.50,223.60 689.75,223.75 688.50,224.17 688.50,216.50"/>
    </edge>
    <edge id=":g10_c2" function="crossing" crossingEdges="g10_g00 g00_g10">
        <lane id=":g10_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="669.50,223.50 669.50,216.50" outlineShape="667.50,223.60 667.50,216.40 671.50,216.50 671.50,224.17 670.25,223.75"/>
    </edge>
    <edge id=":g10_w0" function="walkingarea">
        <lane id=":g10_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="667.50,223.50 667.50,225.50 674.50,232.50 676.50,232.50 676.25,229.75 675.50,227.50 674.25,225.75 672.50,224.50 670.25,223.75"/>
    </edge>
    <edge id=":g10_w1" function="walkingarea">
        <lane id=":g10_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="683.50,232.50 685.50,232.50 692.50,225.50 692.50,223.50 689.75,223.75 687.50,224.50 685.75,225.75 684.50,227.50 683.75,229.75"/>
    </edge>
    <edge id=":g10_w2" function="walkingarea">
        <lane id=":g10_w2_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="688.50,216.50 692.50,216.50 692.50,214.50 667.50,214.50 667.50,216.50 671.50,216.50"/>
    </edge>
    <edge id=":g11_0" function="internal">
        <lane id=":g11_0_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="678.25,312.50 677.58,307.80 675.56,304.44 672.20,302.42 671.50,302.32"/>
    </edge>
    <edge id=":g11_1" function="internal">
        <lane id=":g11_1_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="678.25,312.50 678.25,287.50"/>
    </edge>
    <edge id=":g11_2" function="internal">
        <lane id=":g11_2_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="678.25,312.50 679.11,306.49"/>
    </edge>
    <edge id=":g11_12" function="internal">
        <lane id=":g11_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="671.50,302.32 667.50,301.75"/>
    </edge>
    <edge id=":g11_13" function="internal">
        <lane id=":g11_13_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="679.11,306.49 679.14,306.27 681.81,301.81 686.27,299.14 692.50,298.25"/>
    </edge>
    <edge id=":g11_3" function="internal">
        <lane id=":g11_3_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="692.50,301.75 687.80,302.42 684.44,304.44 682.42,307.80 682.32,308.50"/>
    </edge>
    <edge id=":g11_4" function="internal">
        <lane id=":g11_4_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="692.50,301.75 667.50,301.75"/>
    </edge>
    <edge id=":g11_5" function="internal">
        <lane id=":g11_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="692.50,301.75 686.49,300.89"/>
    </edge>
    <edge id=":g11_14" function="internal">
        <lane id=":g11_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="682.32,308.50 681.75,312.50"/>
    </edge>
    <edge id=":g11_15" function="internal">
        <lane id=":g11_15_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="686.49,300.89 686.27,300.86 681.81,298.19 679.14,293.73 678.25,287.50"/>
    </edge>
    <edge id=":g11_6" function="internal">
        <lane id=":g11_6_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="681.75,287.50 682.42,292.20 684.44,295.56 687.80,297.58 688.50,297.68"/>
    </edge>
    <edge id=":g11_7" function="internal">
        <lane id=":g11_7_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="681.75,287.50 681.75,312.50"/>
    </edge>
    <edge id=":g11_8" function="internal">
        <lane id=":g11_8_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="681.75,287.50 680.89,293.51"/>
    </edge>
    <edge id=":g11_16" function="internal">
        <lane id=":g11_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="688.50,297.68 692.50,298.25"/>
    </edge>
    <edge id=":g11_17" function="internal">
        <lane id=":g11_17_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="680.89,293.51 680.86,293.73 678.19,298.19 673.73,300.86 667.50,301.75"/>
    </edge>
    <edge id=":g11_9" function="internal">
        <lane id=":g11_9_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="667.50,298.25 672.20,297.58 675.56,295.56 677.58,292.20 677.68,291.50"/>
    </edge>
    <edge id=":g11_10" function="internal">
        <lane id=":g11_10_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="667.50,298.25 692.50,298.25"/>
    </edge>
    <edge id=":g11_11" function="internal">
        <lane id=":g11_11_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="667.50,298.25 673.51,299.11"/>
    </edge>
    <edge id=":g11_18" function="internal">
        <lane id=":g11_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="677.68,291.50 678.25,287.50"/>
    </edge>
    <edge id=":g11_19" function="internal">
        <lane id=":g11_19_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="673.51,299.11 673.73,299.14 678.19,301.81 680.86,306.27 681.75,312.50"/>
    </edge>
    <edge id=":g11_c0" function="crossing" crossingEdges="g11_g12 g12_g11">
        <lane id=":g11_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="683.50,310.50 676.50,310.50" outlineShape="683.50,312.50 676.50,312.50 676.25,309.75 675.83,308.50 684.17,308.50 683.75,309.75"/>
    </edge>
    <edge id=":g11_c1" function="crossing" crossingEdges="g11_g21 g21_g11">
        <lane id=":g11_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="690.50,296.50 690.50,303.50" outlineShape="692.50,296.50 692.50,303.50 689.75,303.75 688.50,304.17 688.50,295.83 689.75,296.25"/>
    </edge>
    <edge id=":g11_c2" function="crossing" crossingEdges="g11_g10 g10_g11">
        <lane id=":g11_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="676.50,289.50 683.50,289.50" outlineShape="676.50,287.50 683.50,287.50 683.75,290.25 684.17,291.50 675.83,291.50 676.25,290.25"/>
    </edge>
    <edge id=":g11_c3" function="crossing" crossingEdges="g11_g01 g01_g11">
        <lane id=":g11_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="669.50,303.50 669.50,296.50" outlineShape="667.50,303.50 667.50,296.50 670.25,296.25 671.50,295.83 671.50,304.17 670.25,303.75"/>
    </edge>
    <edge id=":g11_w0" function="walkingarea">
        <lane id=":g11_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="667.50,303.50 667.50,305.50 674.50,312.50 676.50,312.50 676.25,309.75 675.50,307.50 674.25,305.75 672.50,304.50 670.25,303.75"/>
    </edge>
    <edge id=":g11_w1" function="walkingarea">
        <lane id=":g11_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="683.50,312.50 685.50,312.50 692.50,305.50 692.50,303.50 689.75,303.75 687.50,304.50 685.75,305.75 684.50,307.50 683.75,309.75"/>
    </edge>
    <edge id=":g11_w2" function="walkingarea">
        <lane id=":g11_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="692.50,296.50 692.50,294.50 685.50,287.50 683.50,287.50 683.75,290.25 684.50,292.50 685.75,294.25 687.50,295.50 689.75,296.25"/>
    </edge>
    <edge id=":g11_w3" function="walkingarea">
        <lane id=":g11_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="676.50,287.50 674.50,287.50 667.50,294.50 667.50,296.50 670.25,296.25 672.50,295.50 674.25,294.25 675.50,292.50 676.25,290.25"/>
    </edge>
    <edge id=":g12_0" function="internal">
        <lane id=":g12_0_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="692.50,381.75 667.50,381.75"/>
    </edge>
    <edge id=":g12_1" function="internal">
        <lane id=":g12_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="692.50,381.75 686.49,380.89"/>
    </edge>
    <edge id=":g12_6" function="internal">
        <lane id=":g12_6_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="686.49,380.89 686.27,380.86 681.81,378.19 679.14,373.73 678.25,367.50"/>
    </edge>
    <edge id=":g12_2" function="internal">
        <lane id=":g12_2_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="681.75,367.50 682.42,372.20 684.44,375.56 687.80,377.58 692.50,378.25"/>
    </edge>
    <edge id=":g12_3" function="internal">
        <lane id=":g12_3_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="681.75,367.50 680.86,373.73 678.19,378.19 673.73,380.86 667.50,381.75"/>
    </edge>
    <edge id=":g12_4" function="internal">
        <lane id=":g12_4_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="667.50,378.25 672.20,377.58 675.56,375.56 677.58,372.20 677.68,371.50"/>
    </edge>
    <edge id=":g12_5" function="internal">
        <lane id=":g12_5_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="667.50,378.25 692.50,378.25"/>
    </edge>
    <edge id=":g12_7" function="internal">
        <lane id=":g12_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="677.68,371.50 678.25,367.50"/>
    </edge>
    <edge id=":g12_c0" function="crossing" crossingEdges="g12_g22 g22_g12">
        <lane id=":g12_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="690.50,376.50 690.50,383.50" outlineShape="692.50,376.50 692.50,383.50 688.50,383.50 688.50,375.83 689.75,376.25"/>
    </edge>
    <edge id=":g12_c1" function="crossing" crossingEdges="g12_g11 g11_g12">
        <lane id=":g12_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="676.50,369.50 683.50,369.50" outlineShape="676.50,367.50 683.50,367.50 683.75,370.25 684.17,371.50 675.83,371.50 676.25,370.25"/>
    </edge>
    <edge id=":g12_c2" function="crossing" crossingEdges="g12_g02 g02_g12">
        <lane id=":g12_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="669.50,383.50 669.50,376.50" outlineShape="667.50,383.50 667.50,376.50 670.25,376.25 671.50,375.83 671.50,383.50"/>
    </edge>
    <edge id=":g12_w0" function="walkingarea">
        <lane id=":g12_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="671.50,383.50 667.50,383.50 667.50,385.50 692.50,385.50 692.50,383.50 688.50,383.50"/>
    </edge>
    <edge id=":g12_w1" function="walkingarea">
        <lane id=":g12_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="692.50,376.50 692.50,374.50 685.50,367.50 683.50,367.50 683.75,370.25 684.50,372.50 685.75,374.25 687.50,375.50 689.75,376.25"/>
    </edge>
    <edge id=":g12_w2" function="walkingarea">
        <lane id=":g12_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="676.50,367.50 674.50,367.50 667.50,374.50 667.50,376.50 670.25,376.25 672.50,375.50 674.25,374.25 675.50,372.50 676.25,370.25"/>
    </edge>
    <edge id=":g20_0" function="internal">
        <lane id=":g20_0_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="758.25,225.50 758.02,223.86 757.31,222.69 756.14,221.98 754.50,221.75"/>
    </edge>
    <edge id=":g20_1" function="internal">
        <lane id=":g20_1_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="754.50,218.25 757.67,218.70 759.94,220.06 761.30,222.33 761.75,225.50"/>
    </edge>
    <edge id=":g20_c0" function="crossing" crossingEdges="g20_g21 g21_g20">
        <lane id=":g20_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="763.50,223.50 756.50,223.50" outlineShape="763.50,225.50 756.50,225.50 754.50,223.50 754.50,225.50 756.45,225.50 756.50,221.50 763.50,221.50 764.98,221.50 764.28,219.39 762.75,217.25 760.61,215.72 757.86,214.81 754.50,214.50 754.50,216.50 757.25,216.75 759.50,217.50 761.25,218.75 762.50,220.50 763.25,222.75"/>
    </edge>
    <edge id=":g20_w0" function="walkingarea">
        <lane id=":g20_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="754.50,223.50 754.50,225.50 756.50,225.50 756.44,224.89 756.28,224.39 756.00,224.00 755.61,223.72 755.11,223.56"/>
    </edge>
    <edge id=":g20_w1" function="walkingarea">
        <lane id=":g20_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="763.50,225.50 765.50,225.50 765.19,222.14 764.28,219.39 762.75,217.25 760.61,215.72 757.86,214.81 754.50,214.50 754.50,216.50 757.25,216.75 759.50,217.50 761.25,218.75 762.50,220.50 763.25,222.75"/>
    </edge>
    <edge id=":g21_0" function="internal">
        <lane id=":g21_0_0" index="0" disallow="pedestrian" speed="8.33" length="13.30" width="3.50" shape="758.25,312.50 757.58,307.80 755.56,304.44 752.20,302.42 751.50,302.32"/>
    </edge>
    <edge id=":g21_1" function="internal">
        <lane id=":g21_1_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="758.25,312.50 758.25,287.50"/>
    </edge>
    <edge id=":g21_6" function="internal">
        <lane id=":g21_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="751.50,302.32 747.50,301.75"/>
    </edge>
    <edge id=":g21_2" function="internal">
        <lane id=":g21_2_0" index="0" disallow="pedestrian" speed="8.33" length="25.00" width="3.50" shape="761.75,287.50 761.75,312.50"/>
    </edge>
    <edge id=":g21_3" function="internal">
        <lane id=":g21_3_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="761.75,287.50 760.89,293.51"/>
    </edge>
    <edge id=":g21_7" function="internal">
        <lane id=":g21_7_0" index="0" disallow="pedestrian" speed="8.33" length="16.91" width="3.50" shape="760.89,293.51 760.86,293.73 758.19,298.19 753.73,300.86 747.50,301.75"/>
    </edge>
    <edge id=":g21_4" function="internal">
        <lane id=":g21_4_0" index="0" disallow="pedestrian" speed="8.33" length="17.34" width="3.50" shape="747.50,298.25 752.20,297.58 755.56,295.56 757.58,292.20 758.25,287.50"/>
    </edge>
    <edge id=":g21_5" function="internal">
        <lane id=":g21_5_0" index="0" disallow="pedestrian" speed="8.33" length="22.98" width="3.50" shape="747.50,298.25 753.73,299.14 758.19,301.81 760.86,306.27 761.75,312.50"/>
    </edge>
    <edge id=":g21_c0" function="crossing" crossingEdges="g21_g22 g22_g21">
        <lane id=":g21_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="763.50,310.50 756.50,310.50" outlineShape="763.50,312.50 756.50,312.50 756.25,309.75 755.83,308.50 763.50,308.50"/>
    </edge>
    <edge id=":g21_c1" function="crossing" crossingEdges="g21_g20 g20_g21">
        <lane id=":g21_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="756.50,289.50 763.50,289.50" outlineShape="756.50,287.50 763.50,287.50 763.50,291.50 755.83,291.50 756.25,290.25"/>
    </edge>
    <edge id=":g21_c2" function="crossing" crossingEdges="g21_g11 g11_g21">
        <lane id=":g21_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="749.50,303.50 749.50,296.50" outlineShape="747.50,303.50 747.50,296.50 750.25,296.25 751.50,295.83 751.50,304.17 750.25,303.75"/>
    </edge>
    <edge id=":g21_w0" function="walkingarea">
        <lane id=":g21_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="747.50,303.50 747.50,305.50 754.50,312.50 756.50,312.50 756.25,309.75 755.50,307.50 754.25,305.75 752.50,304.50 750.25,303.75"/>
    </edge>
    <edge id=":g21_w1" function="walkingarea">
        <lane id=":g21_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="763.50,308.50 763.50,312.50 765.50,312.50 765.50,287.50 763.50,287.50 763.50,291.50"/>
    </edge>
    <edge id=":g21_w2" function="walkingarea">
        <lane id=":g21_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="756.50,287.50 754.50,287.50 747.50,294.50 747.50,296.50 750.25,296.25 752.50,295.50 754.25,294.25 755.50,292.50 756.25,290.25"/>
    </edge>
    <edge id=":g22_0" function="internal">
        <lane id=":g22_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="761.75,374.50 761.30,377.67 759.94,379.94 757.67,381.30 754.50,381.75"/>
    </edge>
    <edge id=":g22_1" function="internal">
        <lane id=":g22_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="754.50,378.25 756.14,378.02 757.31,377.31 758.02,376.14 758.25,374.50"/>
    </edge>
    <edge id=":g22_c0" function="crossing" crossingEdges="g22_g21 g21_g22">
        <lane id=":g22_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="756.50,376.50 763.50,376.50" outlineShape="756.50,374.50 763.50,374.50 764.98,378.50 765.19,377.86 765.50,374.50 763.50,374.50 763.50,378.50 756.50,378.50 754.50,376.50 755.11,376.44 755.61,376.28 756.00,376.00 756.28,375.61 756.44,375.11"/>
    </edge>
    <edge id=":g22_w0" function="walkingarea">
        <lane id=":g22_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="754.50,383.50 754.50,385.50 757.86,385.19 760.61,384.28 762.75,382.75 764.28,380.61 765.19,377.86 765.50,374.50 763.50,374.50 763.25,377.25 762.50,379.50 761.25,381.25 759.50,382.50 757.25,383.25"/>
    </edge>
    <edge id=":g22_w1" function="walkingarea">
        <lane id=":g22_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="756.50,374.50 754.50,374.50 754.50,376.50 755.11,376.44 755.61,376.28 756.00,376.00 756.28,375.61 756.44,375.11"/>
    </edge>
    <edge id=":h0_0" function="internal">
        <lane id=":h0_0_0" index="0" disallow="pedestrian bicycle" speed="10.01" length="17.63" width="3.50" shape="536.75,303.43 532.81,303.75 529.35,305.54 526.37,308.81 523.87,313.54"/>
    </edge>
    <edge id=":h0_1" function="internal">
        <lane id=":h0_1_0" index="0" disallow="pedestrian bicycle" speed="14.26" length="29.48" width="3.50" shape="536.75,303.43 526.92,301.89 519.34,299.43 514.01,296.08 510.93,291.81"/>
        <lane id=":h0_1_1" index="1" disallow="pedestrian bicycle" speed="13.74" length="27.34" width="3.50" shape="536.75,303.43 528.60,301.95 522.12,299.30 517.31,295.47 514.16,290.47"/>
    </edge>
    <edge id=":h0_3" function="internal">
        <lane id=":h0_3_0" index="0" disallow="pedestrian bicycle" speed="9.91" length="17.24" width="3.50" shape="523.87,286.46 526.34,291.20 529.24,294.47 532.55,296.27 536.29,296.61"/>
    </edge>
    <edge id=":h0_4" function="internal">
        <lane id=":h0_4_0" index="0" disallow="pedestrian bicycle" speed="17.39" length="28.30" width="3.50" shape="523.87,286.46 526.78,294.21 527.75,300.00 526.78,305.79 523.87,313.54"/>
        <lane id=":h0_4_1" index="1" disallow="pedestrian bicycle" speed="16.52" length="25.50" width="3.50" shape="520.63,287.80 523.26,294.78 524.13,300.00 523.26,305.22 520.63,312.20"/>
        <lane id=":h0_4_2" index="2" disallow="pedestrian bicycle" speed="15.61" length="22.71" width="3.50" shape="517.40,289.14 519.73,295.35 520.51,300.00 519.73,304.65 517.40,310.86"/>
    </edge>
    <edge id=":h0_7" function="internal">
        <lane id=":h0_7_0" index="0" disallow="pedestrian bicycle" speed="12.46" length="14.31" width="3.50" shape="507.70,306.85 509.17,302.93 509.66,300.00 509.17,297.07 507.70,293.15"/>
        <lane id=":h0_7_1" index="1" disallow="pedestrian bicycle" speed="13.59" length="17.11" width="3.50" shape="510.93,308.19 512.69,303.50 513.28,300.00 512.69,296.50 510.93,291.81"/>
    </edge>
    <edge id=":h0_9" function="internal">
        <lane id=":h0_9_0" index="0" disallow="pedestrian bicycle" speed="13.64" length="4.39" width="3.50" shape="514.16,309.53 516.49,305.80"/>
    </edge>
    <edge id=":h0_10" function="internal">
        <lane id=":h0_10_0" index="0" disallow="pedestrian bicycle" speed="13.64" length="22.51" width="3.50" shape="516.49,305.80 517.28,304.53 522.00,300.72 528.34,298.08 536.29,296.61"/>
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
        <lane id=":h2_0_0" index="0" disallow="pedestrian bicycle" speed="12.91" length="15.39" width="3.50" shape="307.36,526.42 303.15,528.01 300.00,528.53 296.85,528.01 292.64,526.42"/>
        <lane id=":h2_0_1" index="1" disallow="pedestrian bicycle" speed="11.71" length="12.59" width="3.50" shape="306.02,523.19 302.58,524.48 300.00,524.92 297.42,524.48 293.98,523.19"/>
        <lane id=":h2_0_2" index="2" disallow="pedestrian bicycle" speed="10.38" length="9.79" width="3.50" shape="304.68,519.96 302.00,520.96 300.00,521.30 298.00,520.96 295.32,519.96"/>
    </edge>
    <edge id=":h2_3" function="internal">
        <lane id=":h2_3_0" index="0" disallow="pedestrian bicycle" speed="4.42" length="1.40" width="3.50" shape="299.33,510.25 299.71,510.40 300.00,510.45 300.29,510.40 300.67,510.25"/>
        <lane id=":h2_3_1" index="1" disallow="pedestrian bicycle" speed="7.00" length="4.20" width="3.50" shape="297.99,513.49 299.14,513.92 300.00,514.06 300.86,513.92 302.01,513.49"/>
        <lane id=":h2_3_2" index="2" disallow="pedestrian bicycle" speed="8.85" length="6.99" width="3.50" shape="296.65,516.72 298.57,517.44 300.00,517.68 301.43,517.44 303.35,516.72"/>
    </edge>
    <edge id=":h3_0" function="internal">
        <lane id=":h3_0_0" index="0" disallow="pedestrian bicycle" speed="12.79" length="15.13" width="3.50" shape="145.08,465.35 141.66,463.55 138.78,461.22 136.45,458.34 134.65,454.92"/>
        <lane id=":h3_0_1" index="1" disallow="pedestrian bicycle" speed="11.61" length="12.38" width="3.50" shape="146.41,462.12 143.62,460.65 141.27,458.73 139.35,456.38 137.88,453.59"/>
        <lane id=":h3_0_2" index="2" disallow="pedestrian bicycle" speed="10.29" length="9.63" width="3.50" shape="147.75,458.88 145.58,457.74 143.75,456.25 142.26,454.42 141.12,452.25"/>
    </edge>
    <edge id=":h3_3" function="internal">
        <lane id=":h3_3_0" index="0" disallow="pedestrian bicycle" speed="4.39" length="1.38" width="3.50" shape="150.82,448.23 150.98,448.54 151.20,448.80 151.46,449.02 151.77,449.18"/>
        <lane id=":h3_3_1" index="1" disallow="pedestrian bicycle" speed="6.94" length="4.13" width="3.50" shape="147.59,449.57 148.08,450.50 148.71,451.29 149.50,451.92 150.43,452.41"/>
        <lane id=":h3_3_2" index="2" disallow="pedestrian bicycle" speed="8.77" length="6.88" width="3.50" shape="144.35,450.91 145.17,452.46 146.23,453.77 147.54,454.83 149.09,455.65"/>
    </edge>
    <edge id=":h4_0" function="internal">
        <lane id=":h4_0_0" index="0" disallow="pedestrian bicycle" speed="12.91" length="15.39" width="3.50" shape="73.58,307.36 71.99,303.15 71.47,300.00 71.99,296.85 73.58,292.64"/>
        <lane id=":h4_0_1" index="1" disallow="pedestrian bicycle" speed="11.71" length="12.59" width="3.50" shape="76.81,306.02 75.52,302.58 75.08,300.00 75.52,297.42 76.81,293.98"/>
        <lane id=":h4_0_2" index="2" disallow="pedestrian bicycle" speed="10.38" length="9.79" width="3.50" shape="80.04,304.68 79.04,302.00 78.70,300.00 79.04,298.00 80.04,295.32"/>
    </edge>
    <edge id=":h4_3" function="internal">
        <lane id=":h4_3_0" index="0" disallow="pedestrian bicycle" speed="4.42" length="1.40" width="3.50" shape="89.75,299.33 89.60,299.71 89.55,300.00 89.60,300.29 89.75,300.67"/>
        <lane id=":h4_3_1" index="1" disallow="pedestrian bicycle" speed="7.00" length="4.20" width="3.50" shape="86.51,297.99 86.08,299.14 85.94,300.00 86.08,300.86 86.51,302.01"/>
        <lane id=":h4_3_2" index="2" disallow="pedestrian bicycle" speed="8.85" length="6.99" width="3.50" shape="83.28,296.65 82.56,298.57 82.32,300.00 82.56,301.43 83.28,303.35"/>
    </edge>
    <edge id=":h5_0" function="internal">
        <lane id=":h5_0_0" index="0" disallow="pedestrian bicycle" speed="4.39" length="1.38" width="3.50" shape="151.77,150.82 151.46,150.98 151.20,151.20 150.98,151.46 150.82,151.77"/>
        <lane id=":h5_0_1" index="1" disallow="pedestrian bicycle" speed="6.94" length="4.13" width="3.50" shape="150.43,147.59 149.50,148.08 148.71,148.71 148.08,149.50 147.59,150.43"/>
        <lane id=":h5_0_2" index="2" disallow="pedestrian bicycle" speed="8.77" length="6.88" width="3.50" shape="149.09,144.35 147.54,145.17 146.23,146.23 145.17,147.54 144.35,149.09"/>
    </edge>
    <edge id=":h5_3" function="internal">
        <lane id=":h5_3_0" index="0" disallow="pedestrian bicycle" speed="12.79" length="15.13" width="3.50" shape="134.65,145.08 136.45,141.66 138.78,138.78 141.66,136.45 145.08,134.65"/>
        <lane id=":h5_3_1" index="1" disallow="pedestrian bicycle" speed="11.61" length="12.38" width="3.50" shape="137.88,146.41 139.35,143.62 141.27,141.27 143.62,139.35 146.41,137.88"/>
        <lane id=":h5_3_2" index="2" disallow="pedestrian bicycle" speed="10.29" length="9.63" width="3.50" shape="141.12,147.75 142.26,145.58 143.75,143.75 145.58,142.26 147.75,141.12"/>
    </edge>
    <edge id=":h6_0" function="internal">
        <lane id=":h6_0_0" index="0" disallow="pedestrian bicycle" speed="4.42" length="1.40" width="3.50" shape="300.67,89.75 300.29,89.60 300.00,89.55 299.71,89.60 299.33,89.75"/>
        <lane id=":h6_0_1" index="1" disallow="pedestrian bicycle" speed="7.00" length="4.20" width="3.50" shape="302.01,86.51 300.86,86.08 300.00,85.94 299.14,86.08 297.99,86.51"/>
        <lane id=":h6_0_2" index="2" disallow="pedestrian bicycle" speed="8.85" length="6.99" width="3.50" shape="303.35,83.28 301.43,82.56 300.00,82.32 298.57,82.56 296.65,83.28"/>
    </edge>
    <edge id=":h6_3" function="internal">
        <lane id=":h6_3_0" index="0" disallow="pedestrian bicycle" speed="12.91" length="15.39" width="3.50" shape="292.64,73.58 296.85,71.99 300.00,71.47 303.15,71.99 307.36,73.58"/>
        <lane id=":h6_3_1" index="1" disallow="pedestrian bicycle" speed="11.71" length="12.59" width="3.50" shape="293.98,76.81 297.42,75.52 300.00,75.08 302.58,75.52 306.02,76.81"/>
        <lane id=":h6_3_2" index="2" disallow="pedestrian bicycle" speed="10.38" length="9.79" width="3.50" shape="295.32,80.04 298.00,79.04 300.00,78.70 302.00,79.04 304.68,80.04"/>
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
        <lane id="g00_g01_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="604.50,232.50 604.50,287.50"/>
        <lane id="g00_g01_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="601.75,232.50 601.75,287.50"/>
    </edge>
    <edge id="g00_g10" from="g00" to="g10" priority="1">
        <lane id="g00_g10_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="612.50,215.50 667.50,215.50"/>
        <lane id="g00_g10_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="612.50,218.25 667.50,218.25"/>
    </edge>
    <edge id="g00_h7" from="g00" to="h7" priority="2" shape="600.00,220.00 560.00,180.00 455.60,144.40">
        <lane id="g00_h7_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="125.22" width="3.50" shape="588.31,210.79 559.05,181.53 479.70,154.47"/>
    </edge>
    <edge id="g01_g00" from="g01" to="g00" priority="1">
        <lane id="g01_g00_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="595.50,287.50 595.50,232.50"/>
        <lane id="g01_g00_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="598.25,287.50 598.25,232.50"/>
    </edge>
    <edge id="g01_g02" from="g01" to="g02" priority="1">
        <lane id="g01_g02_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="604.50,312.50 604.50,367.50"/>
        <lane id="g01_g02_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="601.75,312.50 601.75,367.50"/>
    </edge>
    <edge id="g01_g11" from="g01" to="g11" priority="1">
        <lane id="g01_g11_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="612.50,295.50 667.50,295.50"/>
        <lane id="g01_g11_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="612.50,298.25 667.50,298.25"/>
    </edge>
    <edge id="g01_h0" from="g01" to="h0" priority="2" shape="600.00,300.00 560.00,304.00 520.00,300.00">
        <lane id="g01_h0_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="50.91" width="3.50" shape="587.41,303.02 560.00,305.76 536.75,303.43"/>
    </edge>
    <edge id="g02_g01" from="g02" to="g01" priority="1">
        <lane id="g02_g01_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="595.50,367.50 595.50,312.50"/>
        <lane id="g02_g01_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="598.25,367.50 598.25,312.50"/>
    </edge>
    <edge id="g02_g12" from="g02" to="g12" priority="1">
        <lane id="g02_g12_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="612.50,375.50 667.50,375.50"/>
        <lane id="g02_g12_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="612.50,378.25 667.50,378.25"/>
    </edge>
    <edge id="g10_g00" from="g10" to="g00" priority="1">
        <lane id="g10_g00_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="667.50,224.50 612.50,224.50"/>
        <lane id="g10_g00_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="667.50,221.75 612.50,221.75"/>
    </edge>
    <edge id="g10_g11" from="g10" to="g11" priority="1">
        <lane id="g10_g11_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="684.50,232.50 684.50,287.50"/>
        <lane id="g10_g11_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="681.75,232.50 681.75,287.50"/>
    </edge>
    <edge id="g10_g20" from="g10" to="g20" priority="1">
        <lane id="g10_g20_0" index="0" allow="pedestrian" speed="8.33" length="62.00" width="2.00" shape="692.50,215.50 754.50,215.50"/>
        <lane id="g10_g20_1" index="1" disallow="pedestrian" speed="8.33" length="62.00" width="3.50" shape="692.50,218.25 754.50,218.25"/>
    </edge>
    <edge id="g11_g01" from="g11" to="g01" priority="1">
        <lane id="g11_g01_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="667.50,304.50 612.50,304.50"/>
        <lane id="g11_g01_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="667.50,301.75 612.50,301.75"/>
    </edge>
    <edge id="g11_g10" from="g11" to="g10" priority="1">
        <lane id="g11_g10_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="675.50,287.50 675.50,232.50"/>
        <lane id="g11_g10_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="678.25,287.50 678.25,232.50"/>
    </edge>
    <edge id="g11_g12" from="g11" to="g12" priority="1">
        <lane id="g11_g12_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="684.50,312.50 684.50,367.50"/>
        <lane id="g11_g12_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="681.75,312.50 681.75,367.50"/>
    </edge>
    <edge id="g11_g21" from="g11" to="g21" priority="1">
        <lane id="g11_g21_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="692.50,295.50 747.50,295.50"/>
        <lane id="g11_g21_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="692.50,298.25 747.50,298.25"/>
    </edge>
    <edge id="g12_g02" from="g12" to="g02" priority="1">
        <lane id="g12_g02_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="667.50,384.50 612.50,384.50"/>
        <lane id="g12_g02_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="667.50,381.75 612.50,381.75"/>
    </edge>
    <edge id="g12_g11" from="g12" to="g11" priority="1">
        <lane id="g12_g11_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="675.50,367.50 675.50,312.50"/>
        <lane id="g12_g11_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="678.25,367.50 678.25,312.50"/>
    </edge>
    <edge id="g12_g22" from="g12" to="g22" priority="1">
        <lane id="g12_g22_0" index="0" allow="pedestrian" speed="8.33" length="62.00" width="2.00" shape="692.50,375.50 754.50,375.50"/>
        <lane id="g12_g22_1" index="1" disallow="pedestrian" speed="8.33" length="62.00" width="3.50" shape="692.50,378.25 754.50,378.25"/>
    </edge>
    <edge id="g20_g10" from="g20" to="g10" priority="1">
        <lane id="g20_g10_0" index="0" allow="pedestrian" speed="8.33" length="62.00" width="2.00" shape="754.50,224.50 692.50,224.50"/>
        <lane id="g20_g10_1" index="1" disallow="pedestrian" speed="8.33" length="62.00" width="3.50" shape="754.50,221.75 692.50,221.75"/>
    </edge>
    <edge id="g20_g21" from="g20" to="g21" priority="1">
        <lane id="g20_g21_0" index="0" allow="pedestrian" speed="8.33" length="62.00" width="2.00" shape="764.50,225.50 764.50,287.50"/>
        <lane id="g20_g21_1" index="1" disallow="pedestrian" speed="8.33" length="62.00" width="3.50" shape="761.75,225.50 761.75,287.50"/>
    </edge>
    <edge id="g21_g11" from="g21" to="g11" priority="1">
        <lane id="g21_g11_0" index="0" allow="pedestrian" speed="8.33" length="55.00" width="2.00" shape="747.50,304.50 692.50,304.50"/>
        <lane id="g21_g11_1" index="1" disallow="pedestrian" speed="8.33" length="55.00" width="3.50" shape="747.50,301.75 692.50,301.75"/>
    </edge>
    <edge id="g21_g20" from="g21" to="g20" priority="1">
        <lane id="g21_g20_0" index="0" allow="pedestrian" speed="8.33" length="62.00" width="2.00" shape="755.50,287.50 755.50,225.50"/>
        <lane id="g21_g20_1" index="1" disallow="pedestrian" speed="8.33" length="62.00" width="3.50" shape="758.25,287.50 758.25,225.50"/>
    </edge>
    <edge id="g21_g22" from="g21" to="g22" priority="1">
        <lane id="g21_g22_0" index="0" allow="pedestrian" speed="8.33" length="62.00" width="2.00" shape="764.50,312.50 764.50,374.50"/>
        <lane id="g21_g22_1" index="1" disallow="pedestrian" speed="8.33" length="62.00" width="3.50" shape="761.75,312.50 761.75,374.50"/>
    </edge>
    <edge id="g22_g12" from="g22" to="g12" priority="1">
        <lane id="g22_g12_0" index="0" allow="pedestrian" speed="8.33" length="62.00" width="2.00" shape="754.50,384.50 692.50,384.50"/>
        <lane id="g22_g12_1" index="1" disallow="pedestrian" speed="8.33" length="62.00" width="3.50" shape="754.50,381.75 692.50,381.75"/>
    </edge>
    <edge id="g22_g21" from="g22" to="g21" priority="1">
        <lane id="g22_g21_0" index="0" allow="pedestrian" speed="8.33" length="62.00" width="2.00" shape="755.50,374.50 755.50,312.50"/>
        <lane id="g22_g21_1" index="1" disallow="pedestrian" speed="8.33" length="62.00" width="3.50" shape="758.25,374.50 758.25,312.50"/>
    </edge>
    <edge id="h0_g01" from="h0" to="g01" priority="2" shape="520.00,300.00 560.00,296.00 600.00,300.00">
        <lane id="h0_g01_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="50.93" width="3.50" shape="536.29,296.61 560.00,294.24 586.96,296.94"/>
    </edge>
    <edge id="h0_h1" from="h0" to="h1" priority="5">
        <lane id="h0_h1_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="134.48" width="3.50" shape="523.87,313.54 472.44,437.80"/>
        <lane id="h0_h1_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="134.48" width="3.50" shape="520.63,312.20 469.20,436.46"/>
        <lane id="h0_h1_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="134.48" width="3.50" shape="517.40,310.86 465.97,435.12"/>
    </edge>
    <edge id="h0_h7" from="h0" to="h7" priority="5">
        <lane id="h0_h7_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="134.48" width="3.50" shape="507.70,293.15 456.27,168.89"/>
        <lane id="h0_h7_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="134.48" width="3.50" shape="510.93,291.81 459.50,167.56"/>
        <lane id="h0_h7_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="134.48" width="3.50" shape="514.16,290.47 462.74,166.22"/>
    </edge>
    <edge id="h1_g02" from="h1" to="g02" priority="2" shape="455.60,455.60 560.00,420.00 600.00,380.00">
        <lane id="h1_g02_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="125.22" width="3.50" shape="479.70,445.53 559.05,418.47 588.31,389.21"/>
    </edge>
    <edge id="h1_h0" from="h1" to="h0" priority="5">
        <lane id="h1_h0_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="134.48" width="3.50" shape="456.27,431.11 507.70,306.85"/>
        <lane id="h1_h0_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="134.48" width="3.50" shape="459.50,432.44 510.93,308.19"/>
        <lane id="h1_h0_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="134.48" width="3.50" shape="462.74,433.78 514.16,309.53"/>
    </edge>
    <edge id="h1_h2" from="h1" to="h2" priority="5">
        <lane id="h1_h2_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="150.70" width="3.50" shape="446.61,468.79 307.36,526.42"/>
        <lane id="h1_h2_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="150.70" width="3.50" shape="445.27,465.56 306.02,523.19"/>
        <lane id="h1_h2_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="150.70" width="3.50" shape="443.93,462.32 304.68,519.96"/>
    </edge>
    <edge id="h2_h1" from="h2" to="h1" priority="5">
        <lane id="h2_h1_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="150.70" width="3.50" shape="300.67,510.25 439.92,452.62"/>
        <lane id="h2_h1_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="150.70" width="3.50" shape="302.01,513.49 441.25,455.86"/>
        <lane id="h2_h1_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="150.70" width="3.50" shape="303.35,516.72 442.59,459.09"/>
    </edge>
    <edge id="h2_h3" from="h2" to="h3" priority="5">
        <lane id="h2_h3_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="292.64,526.42 145.08,465.35"/>
        <lane id="h2_h3_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="293.98,523.19 146.41,462.12"/>
        <lane id="h2_h3_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="295.32,519.96 147.75,458.88"/>
    </edge>
    <edge id="h3_h2" from="h3" to="h2" priority="5">
        <lane id="h3_h2_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="151.77,449.18 299.33,510.25"/>
        <lane id="h3_h2_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="150.43,452.41 297.99,513.49"/>
        <lane id="h3_h2_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="149.09,455.65 296.65,516.72"/>
    </edge>
    <edge id="h3_h4" from="h3" to="h4" priority="5">
        <lane id="h3_h4_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="134.65,454.92 73.58,307.36"/>
        <lane id="h3_h4_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="137.88,453.59 76.81,306.02"/>
        <lane id="h3_h4_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="141.12,452.25 80.04,304.68"/>
    </edge>
    <edge id="h4_h3" from="h4" to="h3" priority="5">
        <lane id="h4_h3_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="89.75,300.67 150.82,448.23"/>
        <lane id="h4_h3_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="86.51,302.01 147.59,449.57"/>
        <lane id="h4_h3_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="83.28,303.35 144.35,450.91"/>
    </edge>
    <edge id="h4_h5" from="h4" to="h5" priority="5">
        <lane id="h4_h5_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="73.58,292.64 134.65,145.08"/>
        <lane id="h4_h5_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="76.81,293.98 137.88,146.41"/>
        <lane id="h4_h5_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="80.04,295.32 141.12,147.75"/>
    </edge>
    <edge id="h5_h4" from="h5" to="h4" priority="5">
        <lane id="h5_h4_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="150.82,151.77 89.75,299.33"/>
        <lane id="h5_h4_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="147.59,150.43 86.51,297.99"/>
        <lane id="h5_h4_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="144.35,149.09 83.28,296.65"/>
    </edge>
    <edge id="h5_h6" from="h5" to="h6" priority="5">
        <lane id="h5_h6_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="145.08,134.65 292.64,73.58"/>
        <lane id="h5_h6_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="146.41,137.88 293.98,76.81"/>
        <lane id="h5_h6_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="147.75,141.12 295.32,80.04"/>
    </edge>
    <edge id="h6_h5" from="h6" to="h5" priority="5">
        <lane id="h6_h5_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="299.33,89.75 151.77,150.82"/>
        <lane id="h6_h5_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="297.99,86.51 150.43,147.59"/>
        <lane id="h6_h5_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="159.70" width="3.50" shape="296.65,83.28 149.09,144.35"/>
    </edge>
    <edge id="h6_h7" from="h6" to="h7" priority="5">
        <lane id="h6_h7_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="150.70" width="3.50" shape="307.36,73.58 446.61,131.21"/>
        <lane id="h6_h7_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="150.70" width="3.50" shape="306.02,76.81 445.27,134.44"/>
        <lane id="h6_h7_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="150.70" width="3.50" shape="304.68,80.04 443.93,137.68"/>
    </edge>
    <edge id="h7_h0" from="h7" to="h0" priority="5">
        <lane id="h7_h0_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="134.48" width="3.50" shape="472.44,162.20 523.87,286.46"/>
        <lane id="h7_h0_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="134.48" width="3.50" shape="469.20,163.54 520.63,287.80"/>
        <lane id="h7_h0_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="134.48" width="3.50" shape="465.97,164.88 517.40,289.14"/>
    </edge>
    <edge id="h7_h6" from="h7" to="h6" priority="5">
        <lane id="h7_h6_0" index="0" disallow="pedestrian bicycle" speed="25.00" length="150.70" width="3.50" shape="439.92,147.38 300.67,89.75"/>
        <lane id="h7_h6_1" index="1" disallow="pedestrian bicycle" speed="25.00" length="150.70" width="3.50" shape="441.25,144.14 302.01,86.51"/>
        <lane id="h7_h6_2" index="2" disallow="pedestrian bicycle" speed="25.00" length="150.70" width="3.50" shape="442.59,140.91 303.35,83.28"/>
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

    <junction id="g00" type="priority" x="600.00" y="220.00" incLanes="g01_g00_0 g01_g00_1 g10_g00_0 g10_g00_1 :g00_w1_0 :g00_w2_0" intLanes=":g00_0_0 :g00_1_0 :g00_4_0 :g00_5_0 :g00_c0_0 :g00_c1_0" shape="594.50,232.50 605.50,232.50 605.69,230.36 606.28,228.61 607.25,227.25 608.61,226.28 610.36,225.69 612.50,225.50 612.50,214.50 606.86,214.36 601.95,213.95 597.76,213.26 594.30,212.30 591.56,211.06 589.55,209.55 587.08,212.03 589.34,214.66 591.20,217.60 592.64,220.86 593.68,224.42 594.29,228.31" radius="7.00">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="100000" foes="111000" cont="0"/>
        <request index="2" response="010000" foes="110000" cont="1"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000011" foes="000111" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="g01" type="priority" x="600.00" y="300.00" incLanes="g02_g01_0 g02_g01_1 g11_g01_0 g11_g01_1 g00_g01_0 g00_g01_1 h0_g01_0 :g01_w1_0 :g01_w2_0 :g01_w3_0" intLanes=":g01_0_0 :g01_1_0 :g01_2_0 :g01_12_0 :g01_4_0 :g01_13_0 :g01_6_0 :g01_7_0 :g01_8_0 :g01_14_0 :g01_10_0 :g01_15_0 :g01_c0_0 :g01_c1_0 :g01_c2_0" shape="594.50,312.50 605.50,312.50 605.69,310.36 606.28,308.61 607.25,307.25 608.61,306.28 610.36,305.69 612.50,305.50 612.50,294.50 610.36,294.31 608.61,293.72 607.25,292.75 606.28,291.39 605.69,289.64 605.50,287.50 594.50,287.50 594.29,290.06 593.65,292.10 592.58,293.63 591.09,294.65 589.17,295.17 586.83,295.17 587.53,304.76 589.66,304.79 591.40,305.31 592.76,306.35 593.73,307.89 594.31,309.94" radius="7.00">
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
    <junction id="g02" type="priority" x="600.00" y="380.00" incLanes="g12_g02_0 g12_g02_1 g01_g02_0 g01_g02_1 h1_g02_0 :g02_w1_0 :g02_w2_0" intLanes=":g02_0_0 :g02_1_0 :g02_4_0 :g02_3_0 :g02_c0_0 :g02_c1_0" shape="612.50,385.50 612.50,374.50 610.36,374.31 608.61,373.72 607.25,372.75 606.28,371.39 605.69,369.64 605.50,367.50 594.50,367.50 594.48,372.26 594.29,375.94 593.68,378.93 592.42,381.66 590.30,384.54 587.08,387.97 589.55,390.45 591.56,388.94 594.30,387.70 597.76,386.74 601.95,386.05 606.86,385.64" radius="7.00">
        <request index="0" response="101100" foes="111100" cont="0"/>
        <request index="1" response="011000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100001" cont="1"/>
        <request index="3" response="010000" foes="010011" cont="0"/>
        <request index="4" response="000001" foes="001011" cont="0"/>
        <request index="5" response="000010" foes="000111" cont="0"/>
    </junction>
    <junction id="g10" type="priority" x="680.00" y="220.00" incLanes="g11_g10_0 g11_g10_1 g20_g10_0 g20_g10_1 g00_g10_0 g00_g10_1 :g10_w1_0 :g10_w2_0 :g10_w0_0" intLanes=":g10_0_0 :g10_1_0 :g10_6_0 :g10_3_0 :g10_4_0 :g10_7_0 :g10_c0_0 :g10_c1_0 :g10_c2_0" shape="674.50,232.50 685.50,232.50 685.69,230.36 686.28,228.61 687.25,227.25 688.61,226.28 690.36,225.69 692.50,225.50 692.50,214.50 667.50,214.50 667.50,225.50 669.64,225.69 671.39,226.28 672.75,227.25 673.72,228.61 674.31,230.36" radius="7.00">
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
    <junction id="g11" type="traffic_light" x="680.00" y="300.00" incLanes="g12_g11_0 g12_g11_1 g21_g11_0 g21_g11_1 g10_g11_0 g10_g11_1 g01_g11_0 g01_g11_1 :g11_w1_0 :g11_w2_0 :g11_w3_0 :g11_w0_0" intLanes=":g11_12_0 :g11_1_0 :g11_13_0 :g11_14_0 :g11_4_0 :g11_15_0 :g11_16_0 :g11_7_0 :g11_17_0 :g11_18_0 :g11_10_0 :g11_19_0 :g11_c0_0 :g11_c1_0 :g11_c2_0 :g11_c3_0" shape="674.50,312.50 685.50,312.50 685.69,310.36 686.28,308.61 687.25,307.25 688.61,306.28 690.36,305.69 692.50,305.50 692.50,294.50 690.36,294.31 688.61,293.72 687.25,292.75 686.28,291.39 685.69,289.64 685.50,287.50 674.50,287.50 674.31,289.64 673.72,291.39 672.75,292.75 671.39,293.72 669.64,294.31 667.50,294.50 667.50,305.50 669.64,305.69 671.39,306.28 672.75,307.25 673.72,308.61 674.31,310.36" radius="7.00">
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
    <junction id="g12" type="priority" x="680.00" y="380.00" incLanes="g22_g12_0 g22_g12_1 g11_g12_0 g11_g12_1 g02_g12_0 g02_g12_1 :g12_w1_0 :g12_w2_0 :g12_w0_0" intLanes=":g12_0_0 :g12_6_0 :g12_2_0 :g12_3_0 :g12_7_0 :g12_5_0 :g12_c0_0 :g12_c1_0 :g12_c2_0" shape="692.50,385.50 692.50,374.50 690.36,374.31 688.61,373.72 687.25,372.75 686.28,371.39 685.69,369.64 685.50,367.50 674.50,367.50 674.31,369.64 673.72,371.39 672.75,372.75 671.39,373.72 669.64,374.31 667.50,374.50 667.50,385.50" radius="7.00">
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
    <junction id="g20" type="priority" x="760.00" y="220.00" incLanes="g21_g20_0 g21_g20_1 g10_g20_0 g10_g20_1 :g20_w1_0" intLanes=":g20_0_0 :g20_1_0 :g20_c0_0" shape="754.50,225.50 765.50,225.50 765.19,222.14 764.28,219.39 762.75,217.25 760.61,215.72 757.86,214.81 754.50,214.50" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="g21" type="priority" x="760.00" y="300.00" incLanes="g22_g21_0 g22_g21_1 g20_g21_0 g20_g21_1 g11_g21_0 g11_g21_1 :g21_w1_0 :g21_w2_0 :g21_w0_0" intLanes=":g21_6_0 :g21_1_0 :g21_2_0 :g21_7_0 :g21_4_0 :g21_5_0 :g21_c0_0 :g21_c1_0 :g21_c2_0" shape="754.50,312.50 765.50,312.50 765.50,287.50 754.50,287.50 754.31,289.64 753.72,291.39 752.75,292.75 751.39,293.72 749.64,294.31 747.50,294.50 747.50,305.50 749.64,305.69 751.39,306.28 752.75,307.25 753.72,308.61 754.31,310.36" radius="7.00">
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
    <junction id="g22" type="priority" x="760.00" y="380.00" incLanes="g21_g22_0 g21_g22_1 g12_g22_0 g12_g22_1 :g22_w1_0" intLanes=":g22_0_0 :g22_1_0 :g22_c0_0" shape="765.50,374.50 754.50,374.50 754.50,385.50 757.86,385.19 760.61,384.28 762.75,382.75 764.28,380.61 765.19,377.86" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="h0" type="priority" x="520.00" y="300.00" incLanes="g01_h0_0 h7_h0_0 h7_h0_1 h7_h0_2 h1_h0_0 h1_h0_1 h1_h0_2" intLanes=":h0_0_0 :h0_1_0 :h0_1_1 :h0_3_0 :h0_4_0 :h0_4_1 :h0_4_2 :h0_7_0 :h0_7_1 :h0_10_0" shape="536.87,305.20 536.17,294.87 534.02,294.80 532.02,294.15 530.17,292.93 528.46,291.13 526.90,288.75 525.48,285.79 506.08,293.82 507.06,296.32 507.65,298.29 507.85,300.00 507.65,301.71 507.06,303.68 506.08,306.18 525.48,314.21 526.92,311.25 528.54,308.88 530.35,307.09 532.34,305.88 534.51,305.25" radius="6.69">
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
    <junction id="h1" type="priority" x="455.60" y="455.60" incLanes="h0_h1_0 h0_h1_1 h0_h1_2 h2_h1_0 h2_h1_1 h2_h1_2" intLanes=":h1_0_0 :h1_1_0 :h1_1_1 :h1_1_2 :h1_4_0 :h1_4_1 :h1_4_2 :h1_7_0" shape="480.26,447.19 479.13,443.88 476.62,444.53 474.78,444.57 473.60,443.98 473.09,442.76 473.24,440.93 474.05,438.47 454.65,430.44 452.25,435.76 449.79,440.33 447.26,444.14 444.65,447.19 441.98,449.48 439.25,451.00 447.28,470.41 454.87,466.46 459.87,462.41 463.60,458.35 467.37,454.39 472.48,450.63" radius="9.00">
        <request index="0" response="00000000" foes="10000000" cont="0"/>
        <request index="1" response="00000000" foes="10000000" cont="0"/>
        <request index="2" response="00000000" foes="10000000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="00000000" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00000000" cont="0"/>
        <request index="7" response="00001111" foes="00001111" cont="0"/>
    </junction>
    <junction id="h2" type="priority" x="300.00" y="520.00" incLanes="h1_h2_0 h1_h2_1 h1_h2_2 h3_h2_0 h3_h2_1 h3_h2_2" intLanes=":h2_0_0 :h2_0_1 :h2_0_2 :h2_3_0 :h2_3_1 :h2_3_2" shape="308.03,528.04 300.00,508.64 291.97,528.04 295.22,529.32 297.78,530.09 300.00,530.34 302.22,530.09 304.78,529.32" radius="3.72">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="h3" type="priority" x="144.40" y="455.60" incLanes="h2_h3_0 h2_h3_1 h2_h3_2 h4_h3_0 h4_h3_1 h4_h3_2" intLanes=":h3_0_0 :h3_0_1 :h3_0_2 :h3_3_0 :h3_3_1 :h3_3_2" shape="144.41,466.97 152.44,447.56 133.03,455.59 134.27,458.14 135.78,460.43 137.54,462.46 139.57,464.22 141.86,465.73" radius="3.73">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="h4" type="priority" x="80.00" y="300.00" incLanes="h3_h4_0 h3_h4_1 h3_h4_2 h5_h4_0 h5_h4_1 h5_h4_2" intLanes=":h4_0_0 :h4_0_1 :h4_0_2 :h4_3_0 :h4_3_1 :h4_3_2" shape="71.96,308.03 91.36,300.00 71.96,291.97 70.68,295.22 69.91,297.78 69.66,300.00 69.91,302.22 70.68,304.78" radius="3.72">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="h5" type="priority" x="144.40" y="144.40" incLanes="h6_h5_0 h6_h5_1 h6_h5_2 h4_h5_0 h4_h5_1 h4_h5_2" intLanes=":h5_0_0 :h5_0_1 :h5_0_2 :h5_3_0 :h5_3_1 :h5_3_2" shape="152.44,152.44 144.41,133.03 141.86,134.27 139.57,135.78 137.54,137.54 135.78,139.57 134.27,141.86 133.03,144.41" radius="3.73">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="h6" type="priority" x="300.00" y="80.00" incLanes="h7_h6_0 h7_h6_1 h7_h6_2 h5_h6_0 h5_h6_1 h5_h6_2" intLanes=":h6_0_0 :h6_0_1 :h6_0_2 :h6_3_0 :h6_3_1 :h6_3_2" shape="300.00,91.36 308.03,71.96 304.78,70.68 302.22,69.91 300.00,69.66 297.78,69.91 295.22,70.68 291.97,71.96" radius="3.72">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="h7" type="priority" x="455.60" y="144.40" incLanes="h0_h7_0 h0_h7_1 h0_h7_2 g00_h7_0 h6_h7_0 h6_h7_1 h6_h7_2" intLanes=":h7_0_0 :h7_0_1 :h7_0_2 :h7_3_0 :h7_4_0 :h7_4_1 :h7_4_2 :h7_7_0 :h7_7_1 :h7_7_2" shape="454.65,169.56 474.05,161.53 473.24,159.07 473.09,157.24 473.60,156.02 474.78,155.43 476.62,155.47 479.13,156.12 480.26,152.81 472.48,149.37 467.37,145.61 463.60,141.65 459.87,137.59 454.87,133.54 447.28,129.59 439.25,149.00 441.98,150.52 444.65,152.81 447.26,155.86 449.79,159.67 452.25,164.24" radius="9.00">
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

    <junction id=":g00_4_0" type="internal" x="602.32" y="228.50" incLanes=":g00_2_0" intLanes=":g00_c0_0 :g00_c1_0"/>
    <junction id=":g00_5_0" type="internal" x="609.67" y="221.29" incLanes=":g00_3_0 g01_g00_1" intLanes=":g00_0_0 :g00_1_0 :g00_c1_0"/>
    <junction id=":g01_12_0" type="internal" x="602.32" y="308.50" incLanes=":g01_3_0" intLanes=":g01_7_0 :g01_11_0 :g01_c0_0 :g01_c1_0"/>
    <junction id=":g01_13_0" type="internal" x="606.27" y="300.86" incLanes=":g01_5_0 h0_g01_0" intLanes=":g01_1_0 :g01_2_0 :g01_7_0 :g01_8_0 :g01_9_0 :g01_10_0 :g01_c1_0 :g01_c2_0"/>
    <junction id=":g01_14_0" type="internal" x="597.63" y="291.50" incLanes=":g01_9_0" intLanes=":g01_1_0 :g01_5_0 :g01_c2_0"/>
    <junction id=":g01_15_0" type="internal" x="595.30" y="299.72" incLanes=":g01_11_0 g11_g01_1" intLanes=":g01_1_0 :g01_2_0 :g01_3_0 :g01_4_0 :g01_7_0 :g01_8_0 :g01_c0_0"/>
    <junction id=":g02_4_0" type="internal" x="597.82" y="371.50" incLanes=":g02_2_0" intLanes=":g02_0_0 :g02_c1_0"/>
    <junction id=":g10_6_0" type="internal" x="682.32" y="228.50" incLanes=":g10_2_0" intLanes=":g10_5_0 :g10_c0_0 :g10_c1_0"/>
    <junction id=":g10_7_0" type="internal" x="673.51" y="219.11" incLanes=":g10_5_0 g20_g10_1" intLanes=":g10_1_0 :g10_2_0 :g10_3_0 :g10_c0_0 :g10_c2_0"/>
    <junction id=":g11_12_0" type="internal" x="671.50" y="302.32" incLanes=":g11_0_0" intLanes=":g11_4_0 :g11_8_0 :g11_c0_0 :g11_c3_0"/>
    <junction id=":g11_13_0" type="internal" x="679.11" y="306.49" incLanes=":g11_2_0 g10_g11_1" intLanes=":g11_4_0 :g11_5_0 :g11_6_0 :g11_7_0 :g11_10_0 :g11_11_0 :g11_c0_0 :g11_c1_0"/>
    <junction id=":g11_14_0" type="internal" x="682.32" y="308.50" incLanes=":g11_3_0" intLanes=":g11_7_0 :g11_11_0 :g11_c0_0 :g11_c1_0"/>
    <junction id=":g11_15_0" type="internal" x="686.49" y="300.89" incLanes=":g11_5_0 g01_g11_1" intLanes=":g11_1_0 :g11_2_0 :g11_7_0 :g11_8_0 :g11_9_0 :g11_10_0 :g11_c1_0 :g11_c2_0"/>
    <junction id=":g11_16_0" type="internal" x="688.50" y="297.68" incLanes=":g11_6_0" intLanes=":g11_2_0 :g11_10_0 :g11_c1_0 :g11_c2_0"/>
    <junction id=":g11_17_0" type="internal" x="680.89" y="293.51" incLanes=":g11_8_0 g12_g11_1" intLanes=":g11_0_0 :g11_1_0 :g11_4_0 :g11_5_0 :g11_10_0 :g11_11_0 :g11_c2_0 :g11_c3_0"/>
    <junction id=":g11_18_0" type="internal" x="677.68" y="291.50" incLanes=":g11_9_0" intLanes=":g11_1_0 :g11_5_0 :g11_c2_0 :g11_c3_0"/>
    <junction id=":g11_19_0" type="internal" x="673.51" y="299.11" incLanes=":g11_11_0 g21_g11_1" intLanes=":g11_1_0 :g11_2_0 :g11_3_0 :g11_4_0 :g11_7_0 :g11_8_0 :g11_c0_0 :g11_c3_0"/>
    <junction id=":g12_6_0" type="internal" x="686.49" y="380.89" incLanes=":g12_1_0 g02_g12_1" intLanes=":g12_3_0 :g12_4_0 :g12_5_0 :g12_c0_0 :g12_c1_0"/>
    <junction id=":g12_7_0" type="internal" x="677.68" y="371.50" incLanes=":g12_4_0" intLanes=":g12_1_0 :g12_c1_0 :g12_c2_0"/>
    <junction id=":g21_6_0" type="internal" x="751.50" y="302.32" incLanes=":g21_0_0" intLanes=":g21_3_0 :g21_c0_0 :g21_c2_0"/>
    <junction id=":g21_7_0" type="internal" x="760.89" y="293.51" incLanes=":g21_3_0 g22_g21_1" intLanes=":g21_0_0 :g21_1_0 :g21_5_0 :g21_c1_0 :g21_c2_0"/>
    <junction id=":h0_10_0" type="internal" x="516.49" y="305.80" incLanes=":h0_9_0 h7_h0_0 h7_h0_1 h7_h0_2" intLanes=":h0_1_0 :h0_1_1 :h0_3_0 :h0_4_0 :h0_4_1 :h0_4_2"/>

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
