<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-15.43,103.27,915.43,590.00" origBoundary="-15.43,103.27,915.43,590.00" projParameter="!"/>

    <edge id=":a_merge_0" function="internal">
        <lane id=":a_merge_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="17.41" width="3.50" shape="799.75,146.12 795.30,143.72 792.22,142.17 789.05,140.79 784.37,138.90"/>
        <lane id=":a_merge_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="17.41" width="3.50" shape="801.42,143.04 796.87,140.59 793.70,139.00 790.46,137.59 785.67,135.65"/>
        <lane id=":a_merge_0_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="17.41" width="3.50" shape="803.09,139.97 798.43,137.46 795.19,135.83 791.87,134.38 786.97,132.40"/>
    </edge>
    <edge id=":a_off_0" function="internal">
        <lane id=":a_off_0_0" index="0" disallow="pedestrian bicycle" speed="15.14" length="25.88" width="3.50" shape="755.43,470.08 761.72,468.04 767.10,464.80 771.58,460.36 775.16,454.72"/>
    </edge>
    <edge id=":a_off_1" function="internal">
        <lane id=":a_off_1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="27.89" width="3.50" shape="755.43,470.08 763.45,468.47 768.95,467.28 774.28,465.58 781.78,462.41"/>
        <lane id=":a_off_1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="27.89" width="3.50" shape="756.16,473.50 764.29,471.87 769.86,470.68 775.26,468.96 782.87,465.75"/>
        <lane id=":a_off_1_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="27.89" width="3.50" shape="756.89,476.92 765.05,475.07 770.57,473.54 776.02,471.73 783.96,469.08"/>
    </edge>
    <edge id=":a_on_0" function="internal">
        <lane id=":a_on_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="21.93" width="3.50" shape="874.26,222.06 871.34,216.38 869.22,212.55 866.90,208.84 863.39,203.51"/>
        <lane id=":a_on_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="21.93" width="3.50" shape="877.38,220.48 874.40,214.69 872.25,210.79 869.89,207.01 866.30,201.58"/>
        <lane id=":a_on_0_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="21.93" width="3.50" shape="880.50,218.89 877.47,213.00 875.27,209.03 872.87,205.18 869.22,199.65"/>
    </edge>
    <edge id=":a_on_3" function="internal">
        <lane id=":a_on_3_0" index="0" disallow="pedestrian bicycle" speed="9.01" length="17.44" width="3.50" shape="857.78,220.67 861.16,217.34 862.74,213.70 862.51,209.73 860.47,205.44"/>
    </edge>
    <edge id=":ae1_0" function="internal">
        <lane id=":ae1_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="595.29,423.02 595.36,423.08"/>
        <lane id=":ae1_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="592.82,425.49 593.02,425.68"/>
        <lane id=":ae1_0_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="590.34,427.97 590.67,428.28"/>
    </edge>
    <edge id=":ae2_0" function="internal">
        <lane id=":ae2_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.29" width="3.50" shape="595.35,176.93 595.28,176.99"/>
        <lane id=":ae2_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.29" width="3.50" shape="593.02,174.32 592.81,174.52"/>
        <lane id=":ae2_0_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="0.29" width="3.50" shape="590.68,171.71 590.33,172.04"/>
    </edge>
    <edge id=":aw1_0" function="internal">
        <lane id=":aw1_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="326.79,445.49 326.46,445.80"/>
        <lane id=":aw1_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="324.31,443.01 324.11,443.20"/>
        <lane id=":aw1_0_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="321.84,440.54 321.77,440.60"/>
    </edge>
    <edge id=":aw2_0" function="internal">
        <lane id=":aw2_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="326.46,154.20 326.79,154.51"/>
        <lane id=":aw2_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="324.11,156.80 324.31,156.99"/>
        <lane id=":aw2_0_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="321.77,159.40 321.84,159.46"/>
    </edge>
    <edge id=":b_merge_0" function="internal">
        <lane id=":b_merge_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="17.39" width="3.50" shape="608.33,473.27 603.85,470.49 600.84,468.52 597.92,466.40 593.73,463.21"/>
        <lane id=":b_merge_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="17.39" width="3.50" shape="610.17,470.29 605.78,467.57 602.83,465.63 599.96,463.56 595.86,460.43"/>
        <lane id=":b_merge_0_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="17.39" width="3.50" shape="612.01,467.31 607.71,464.65 604.81,462.75 602.01,460.72 597.99,457.65"/>
    </edge>
    <edge id=":b_off_0" function="internal">
        <lane id=":b_off_0_0" index="0" disallow="pedestrian bicycle" speed="18.05" length="21.45" width="3.50" shape="863.01,446.81 858.78,452.43 856.28,457.51 854.92,462.02 854.08,465.98"/>
    </edge>
    <edge id=":b_off_1" function="internal">
        <lane id=":b_off_1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="21.90" width="3.50" shape="863.01,446.81 858.52,451.64 855.20,454.72 851.60,457.47 846.23,461.33"/>
        <lane id=":b_off_1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="21.90" width="3.50" shape="860.41,444.47 855.99,449.21 852.72,452.23 849.16,454.93 843.88,458.72"/>
        <lane id=":b_off_1_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="21.90" width="3.50" shape="857.81,442.13 853.46,446.79 850.23,449.74 846.72,452.38 841.52,456.10"/>
    </edge>
    <edge id=":b_on_0" function="internal">
        <lane id=":b_on_0_0" index="0" disallow="pedestrian bicycle" speed="15.53" length="19.57" width="3.50" shape="679.56,513.81 677.40,510.59 674.46,507.48 670.28,504.61 664.45,502.12"/>
    </edge>
    <edge id=":b_on_1" function="internal">
        <lane id=":b_on_1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="18.61" width="3.50" shape="684.12,502.72 678.57,501.69 674.73,501.14 670.95,500.39 665.55,498.79"/>
        <lane id=":b_on_1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="18.61" width="3.50" shape="684.85,499.29 679.41,498.29 675.65,497.76 671.94,497.03 666.66,495.47"/>
        <lane id=":b_on_1_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="18.61" width="3.50" shape="685.57,495.87 680.25,494.89 676.57,494.38 672.93,493.67 667.76,492.15"/>
    </edge>
    <edge id=":be1_0" function="internal">
        <lane id=":be1_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.23" width="3.50" shape="573.49,445.75 573.21,445.49"/>
        <lane id=":be1_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.23" width="3.50" shape="575.85,443.17 575.69,443.01"/>
        <lane id=":be1_0_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="0.23" width="3.50" shape="578.22,440.59 578.16,440.54"/>
    </edge>
    <edge id=":be2_0" function="internal">
        <lane id=":be2_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="573.21,154.51 573.54,154.20"/>
        <lane id=":be2_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="575.69,156.99 575.89,156.80"/>
        <lane id=":be2_0_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="578.16,159.46 578.23,159.40"/>
    </edge>
    <edge id=":bw1_0" function="internal">
        <lane id=":bw1_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="304.64,423.08 304.71,423.02"/>
        <lane id=":bw1_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="306.98,425.68 307.18,425.49"/>
        <lane id=":bw1_0_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="309.33,428.28 309.66,427.97"/>
    </edge>
    <edge id=":bw2_0" function="internal">
        <lane id=":bw2_0_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="304.71,176.98 304.64,176.92"/>
        <lane id=":bw2_0_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="307.18,174.51 306.98,174.32"/>
        <lane id=":bw2_0_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="0.27" width="3.50" shape="309.66,172.03 309.33,171.72"/>
    </edge>
    <edge id=":g00.g01_0" function="internal">
        <lane id=":g00.g01_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="648.25,244.27 648.25,244.06 648.25,243.91 648.26,243.77 648.29,243.56"/>
    </edge>
    <edge id=":g00.g01_1" function="internal">
        <lane id=":g00.g01_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="651.77,243.90 651.76,244.01 651.75,244.09 651.75,244.16 651.75,244.27"/>
    </edge>
    <edge id=":g00.g01_c0" function="crossing" crossingEdges="g00_g01 g01_g00">
        <lane id=":g00.g01_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="653.50,242.27 646.50,242.27" outlineShape="653.50,244.27 646.50,244.27 644.55,243.19 644.53,243.42 644.52,243.59 644.51,243.73 644.50,243.87 644.50,244.04 644.50,244.27 646.45,244.27 646.50,240.27 653.50,240.27 655.11,244.23 653.51,244.07"/>
    </edge>
    <edge id=":g00.g01_w0" function="walkingarea">
        <lane id=":g00.g01_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="646.54,243.39 644.55,243.19 644.53,243.42 644.52,243.59 644.51,243.73 644.50,243.87 644.50,244.04 644.50,244.27 646.50,244.27 646.50,244.08 646.50,243.94 646.51,243.83 646.51,243.71 646.53,243.57"/>
    </edge>
    <edge id=":g00.g01_w1" function="walkingarea">
        <lane id=":g00.g01_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="653.50,244.27 655.50,244.27 653.51,244.07 653.51,244.12 653.50,244.15 653.50,244.17 653.50,244.20 653.50,244.23"/>
    </edge>
    <edge id=":g00.g10_0" function="internal">
        <lane id=":g00.g10_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="664.27,231.75 664.16,231.75 664.09,231.75 664.01,231.76 663.90,231.77"/>
    </edge>
    <edge id=":g00.g10_1" function="internal">
        <lane id=":g00.g10_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="663.56,228.29 663.77,228.26 663.91,228.25 664.06,228.25 664.27,228.25"/>
    </edge>
    <edge id=":g00.g10_c0" function="crossing" crossingEdges="g00_g10 g10_g00">
        <lane id=":g00.g10_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="662.27,226.50 662.27,233.50" outlineShape="664.27,226.40 664.27,233.60 664.23,235.11 664.27,235.50 664.27,233.50 660.27,233.50 660.27,226.50 663.19,224.55 663.39,226.54 663.57,226.53 663.71,226.51 663.83,226.51 663.94,226.50 664.08,226.50"/>
    </edge>
    <edge id=":g00.g10_w0" function="walkingarea">
        <lane id=":g00.g10_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="664.07,233.51 664.27,235.50 664.27,233.50 664.23,233.50 664.20,233.50 664.17,233.50 664.15,233.50 664.12,233.51"/>
    </edge>
    <edge id=":g00.g10_w1" function="walkingarea">
        <lane id=":g00.g10_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="664.27,226.50 664.27,224.50 664.04,224.50 663.87,224.50 663.73,224.51 663.59,224.52 663.42,224.53 663.19,224.55 663.39,226.54 663.57,226.53 663.71,226.51 663.83,226.51 663.94,226.50 664.08,226.50"/>
    </edge>
    <edge id=":g01_0" function="internal">
        <lane id=":g01_0_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="648.25,314.50 648.25,285.50"/>
    </edge>
    <edge id=":g01_1" function="internal">
        <lane id=":g01_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="648.25,314.50 649.11,308.49"/>
    </edge>
    <edge id=":g01_6" function="internal">
        <lane id=":g01_6_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="649.11,308.49 649.27,307.39 652.31,302.31 657.39,299.27 664.50,298.25"/>
    </edge>
    <edge id=":g01_2" function="internal">
        <lane id=":g01_2_0" index="0" disallow="pedestrian" speed="8.33" length="20.56" width="3.50" shape="664.50,301.75 658.92,302.55 654.94,304.94 652.55,308.92 651.75,314.50"/>
    </edge>
    <edge id=":g01_3" function="internal">
        <lane id=":g01_3_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="664.50,301.75 657.39,300.73 652.31,297.69 649.27,292.61 648.25,285.50"/>
    </edge>
    <edge id=":g01_4" function="internal">
        <lane id=":g01_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="651.75,285.50 652.55,291.08 654.94,295.06 658.92,297.45 660.50,297.68"/>
    </edge>
    <edge id=":g01_5" function="internal">
        <lane id=":g01_5_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="651.75,285.50 651.75,314.50"/>
    </edge>
    <edge id=":g01_7" function="internal">
        <lane id=":g01_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="660.50,297.68 664.50,298.25"/>
    </edge>
    <edge id=":g01_c0" function="crossing" crossingEdges="g01_g02 g02_g01">
        <lane id=":g01_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="653.50,312.50 646.50,312.50" outlineShape="653.50,314.50 646.50,314.50 646.50,310.50 654.02,310.50 653.81,311.14"/>
    </edge>
    <edge id=":g01_c1" function="crossing" crossingEdges="g01_g11 g11_g01">
        <lane id=":g01_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="662.50,296.50 662.50,303.50" outlineShape="664.50,296.50 664.50,303.50 661.14,303.81 660.50,304.02 660.50,295.98 661.14,296.19"/>
    </edge>
    <edge id=":g01_c2" function="crossing" crossingEdges="g01_g00 g00_g01">
        <lane id=":g01_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="646.50,287.50 653.50,287.50" outlineShape="646.50,285.50 653.50,285.50 653.81,288.86 654.02,289.50 646.50,289.50"/>
    </edge>
    <edge id=":g01_w0" function="walkingarea">
        <lane id=":g01_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="646.50,289.50 646.50,285.50 644.50,285.50 644.50,314.50 646.50,314.50 646.50,310.50"/>
    </edge>
    <edge id=":g01_w1" function="walkingarea">
        <lane id=":g01_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="653.50,314.50 655.50,314.50 664.50,305.50 664.50,303.50 661.14,303.81 658.39,304.72 656.25,306.25 654.72,308.39 653.81,311.14"/>
    </edge>
    <edge id=":g01_w2" function="walkingarea">
        <lane id=":g01_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="664.50,296.50 664.50,294.50 655.50,285.50 653.50,285.50 653.81,288.86 654.72,291.61 656.25,293.75 658.39,295.28 661.14,296.19"/>
    </edge>
    <edge id=":g02.g01_0" function="internal">
        <lane id=":g02.g01_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="648.29,356.44 648.26,356.23 648.25,356.09 648.25,355.94 648.25,355.73"/>
    </edge>
    <edge id=":g02.g01_1" function="internal">
        <lane id=":g02.g01_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="651.75,355.73 651.75,355.84 651.75,355.91 651.76,355.99 651.77,356.10"/>
    </edge>
    <edge id=":g02.g01_c0" function="crossing" crossingEdges="g02.g01.g12 g02.g12.g01">
        <lane id=":g02.g01_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="653.31,353.94 646.35,354.62" outlineShape="653.51,355.93 646.54,356.61 644.50,355.73 644.50,355.96 644.50,356.13 644.51,356.27 644.52,356.41 644.53,356.58 644.55,356.81 646.44,356.62 646.15,352.63 653.12,351.94 655.11,355.73 653.50,355.73"/>
    </edge>
    <edge id=":g02.g01_w0" function="walkingarea">
        <lane id=":g02.g01_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="646.50,355.73 644.50,355.73 644.50,355.96 644.50,356.13 644.51,356.27 644.52,356.41 644.53,356.58 644.55,356.81 646.54,356.61 646.53,356.43 646.51,356.29 646.51,356.17 646.50,356.06 646.50,355.92"/>
    </edge>
    <edge id=":g02.g01_w1" function="walkingarea">
        <lane id=":g02.g01_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="653.51,355.93 655.50,355.73 653.50,355.73 653.50,355.77 653.50,355.80 653.50,355.83 653.50,355.85 653.51,355.88"/>
    </edge>
    <edge id=":g02.g12_0" function="internal">
        <lane id=":g02.g12_0_0" index="0" disallow="pedestrian" speed="7.96" length="0.71" width="3.50" shape="664.27,371.75 664.06,371.75 663.91,371.75 663.77,371.74 663.56,371.71"/>
    </edge>
    <edge id=":g02.g12_1" function="internal">
        <lane id=":g02.g12_1_0" index="0" disallow="pedestrian" speed="7.96" length="0.37" width="3.50" shape="663.90,368.23 664.01,368.24 664.09,368.25 664.16,368.25 664.27,368.25"/>
    </edge>
    <edge id=":g02.g12_c0" function="crossing" crossingEdges="g02_g12 g12_g02">
        <lane id=":g02.g12_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="662.27,366.50 662.27,373.50" outlineShape="664.27,366.50 664.27,373.50 663.19,375.45 663.42,375.47 663.59,375.48 663.73,375.49 663.87,375.50 664.04,375.50 664.27,375.50 664.27,373.55 660.27,373.50 660.27,366.50 664.23,364.89 664.07,366.49"/>
    </edge>
    <edge id=":g02.g12_w0" function="walkingarea">
        <lane id=":g02.g12_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="663.39,373.46 663.19,375.45 663.42,375.47 663.59,375.48 663.73,375.49 663.87,375.50 664.04,375.50 664.27,375.50 664.27,373.50 664.08,373.50 663.94,373.50 663.83,373.49 663.71,373.49 663.57,373.47"/>
    </edge>
    <edge id=":g02.g12_w1" function="walkingarea">
        <lane id=":g02.g12_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="664.27,366.50 664.27,364.50 664.07,366.49 664.12,366.49 664.15,366.50 664.17,366.50 664.20,366.50 664.23,366.50"/>
    </edge>
    <edge id=":g10_0" function="internal">
        <lane id=":g10_0_0" index="0" disallow="pedestrian" speed="8.33" length="20.56" width="3.50" shape="718.25,244.50 717.45,238.92 715.06,234.94 711.08,232.55 705.50,231.75"/>
    </edge>
    <edge id=":g10_1" function="internal">
        <lane id=":g10_1_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="718.25,244.50 719.27,237.39 722.31,232.31 727.39,229.27 734.50,228.25"/>
    </edge>
    <edge id=":g10_2" function="internal">
        <lane id=":g10_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="734.50,231.75 728.92,232.55 724.94,234.94 722.55,238.92 722.32,240.50"/>
    </edge>
    <edge id=":g10_3" function="internal">
        <lane id=":g10_3_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="734.50,231.75 705.50,231.75"/>
    </edge>
    <edge id=":g10_6" function="internal">
        <lane id=":g10_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="722.32,240.50 721.75,244.50"/>
    </edge>
    <edge id=":g10_4" function="internal">
        <lane id=":g10_4_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="705.50,228.25 734.50,228.25"/>
    </edge>
    <edge id=":g10_5" function="internal">
        <lane id=":g10_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="705.50,228.25 711.51,229.11"/>
    </edge>
    <edge id=":g10_7" function="internal">
        <lane id=":g10_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="711.51,229.11 712.61,229.27 717.69,232.31 720.73,237.39 721.75,244.50"/>
    </edge>
    <edge id=":g10_c0" function="crossing" crossingEdges="g10_g11 g11_g10">
        <lane id=":g10_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="723.50,242.50 716.50,242.50" outlineShape="723.50,244.50 716.50,244.50 716.19,241.14 715.98,240.50 724.02,240.50 723.81,241.14"/>
    </edge>
    <edge id=":g10_c1" function="crossing" crossingEdges="g10_g20 g20_g10">
        <lane id=":g10_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="732.50,226.50 732.50,233.50" outlineShape="734.50,226.40 734.50,233.60 731.14,233.81 730.50,234.02 730.50,226.50"/>
    </edge>
    <edge id=":g10_c2" function="crossing" crossingEdges="g10_g00 g00_g10">
        <lane id=":g10_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="707.50,233.50 707.50,226.50" outlineShape="705.50,233.60 705.50,226.40 709.50,226.50 709.50,234.02 708.86,233.81"/>
    </edge>
    <edge id=":g10_w0" function="walkingarea">
        <lane id=":g10_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="705.50,233.50 705.50,235.50 714.50,244.50 716.50,244.50 716.19,241.14 715.28,238.39 713.75,236.25 711.61,234.72 708.86,233.81"/>
    </edge>
    <edge id=":g10_w1" function="walkingarea">
        <lane id=":g10_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="723.50,244.50 725.50,244.50 734.50,235.50 734.50,233.50 731.14,233.81 728.39,234.72 726.25,236.25 724.72,238.39 723.81,241.14"/>
    </edge>
    <edge id=":g10_w2" function="walkingarea">
        <lane id=":g10_w2_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="730.50,226.50 734.50,226.50 734.50,224.50 705.50,224.50 705.50,226.50 709.50,226.50"/>
    </edge>
    <edge id=":g11_0" function="internal">
        <lane id=":g11_0_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="718.25,314.50 717.45,308.92 715.06,304.94 711.08,302.55 709.50,302.32"/>
    </edge>
    <edge id=":g11_1" function="internal">
        <lane id=":g11_1_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="718.25,314.50 718.25,285.50"/>
    </edge>
    <edge id=":g11_2" function="internal">
        <lane id=":g11_2_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="718.25,314.50 719.11,308.49"/>
    </edge>
    <edge id=":g11_12" function="internal">
        <lane id=":g11_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="709.50,302.32 705.50,301.75"/>
    </edge>
    <edge id=":g11_13" function="internal">
        <lane id=":g11_13_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="719.11,308.49 719.27,307.39 722.31,302.31 727.39,299.27 734.50,298.25"/>
    </edge>
    <edge id=":g11_3" function="internal">
        <lane id=":g11_3_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="734.50,301.75 728.92,302.55 724.94,304.94 722.55,308.92 722.32,310.50"/>
    </edge>
    <edge id=":g11_4" function="internal">
        <lane id=":g11_4_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="734.50,301.75 705.50,301.75"/>
    </edge>
    <edge id=":g11_5" function="internal">
        <lane id=":g11_5_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="734.50,301.75 728.49,300.89"/>
    </edge>
    <edge id=":g11_14" function="internal">
        <lane id=":g11_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="722.32,310.50 721.75,314.50"/>
    </edge>
    <edge id=":g11_15" function="internal">
        <lane id=":g11_15_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="728.49,300.89 727.39,300.73 722.31,297.69 719.27,292.61 718.25,285.50"/>
    </edge>
    <edge id=":g11_6" function="internal">
        <lane id=":g11_6_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="721.75,285.50 722.55,291.08 724.94,295.06 728.92,297.45 730.50,297.68"/>
    </edge>
    <edge id=":g11_7" function="internal">
        <lane id=":g11_7_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="721.75,285.50 721.75,314.50"/>
    </edge>
    <edge id=":g11_8" function="internal">
        <lane id=":g11_8_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="721.75,285.50 720.89,291.51"/>
    </edge>
    <edge id=":g11_16" function="internal">
        <lane id=":g11_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="730.50,297.68 734.50,298.25"/>
    </edge>
    <edge id=":g11_17" function="internal">
        <lane id=":g11_17_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="720.89,291.51 720.73,292.61 717.69,297.69 712.61,300.73 705.50,301.75"/>
    </edge>
    <edge id=":g11_9" function="internal">
        <lane id=":g11_9_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="705.50,298.25 711.08,297.45 715.06,295.06 717.45,291.08 717.68,289.50"/>
    </edge>
    <edge id=":g11_10" function="internal">
        <lane id=":g11_10_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="705.50,298.25 734.50,298.25"/>
    </edge>
    <edge id=":g11_11" function="internal">
        <lane id=":g11_11_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="705.50,298.25 711.51,299.11"/>
    </edge>
    <edge id=":g11_18" function="internal">
        <lane id=":g11_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="717.68,289.50 718.25,285.50"/>
    </edge>
    <edge id=":g11_19" function="internal">
        <lane id=":g11_19_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="711.51,299.11 712.61,299.27 717.69,302.31 720.73,307.39 721.75,314.50"/>
    </edge>
    <edge id=":g11_c0" function="crossing" crossingEdges="g11_g12 g12_g11">
        <lane id=":g11_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="723.50,312.50 716.50,312.50" outlineShape="723.50,314.50 716.50,314.50 716.19,311.14 715.98,310.50 724.02,310.50 723.81,311.14"/>
    </edge>
    <edge id=":g11_c1" function="crossing" crossingEdges="g11_g21 g21_g11">
        <lane id=":g11_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="732.50,296.50 732.50,303.50" outlineShape="734.50,296.50 734.50,303.50 731.14,303.81 730.50,304.02 730.50,295.98 731.14,296.19"/>
    </edge>
    <edge id=":g11_c2" function="crossing" crossingEdges="g11_g10 g10_g11">
        <lane id=":g11_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="716.50,287.50 723.50,287.50" outlineShape="716.50,285.50 723.50,285.50 723.81,288.86 724.02,289.50 715.98,289.50 716.19,288.86"/>
    </edge>
    <edge id=":g11_c3" function="crossing" crossingEdges="g11_g01 g01_g11">
        <lane id=":g11_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="707.50,303.50 707.50,296.50" outlineShape="705.50,303.50 705.50,296.50 708.86,296.19 709.50,295.98 709.50,304.02 708.86,303.81"/>
    </edge>
    <edge id=":g11_w0" function="walkingarea">
        <lane id=":g11_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="705.50,303.50 705.50,305.50 714.50,314.50 716.50,314.50 716.19,311.14 715.28,308.39 713.75,306.25 711.61,304.72 708.86,303.81"/>
    </edge>
    <edge id=":g11_w1" function="walkingarea">
        <lane id=":g11_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="723.50,314.50 725.50,314.50 734.50,305.50 734.50,303.50 731.14,303.81 728.39,304.72 726.25,306.25 724.72,308.39 723.81,311.14"/>
    </edge>
    <edge id=":g11_w2" function="walkingarea">
        <lane id=":g11_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="734.50,296.50 734.50,294.50 725.50,285.50 723.50,285.50 723.81,288.86 724.72,291.61 726.25,293.75 728.39,295.28 731.14,296.19"/>
    </edge>
    <edge id=":g11_w3" function="walkingarea">
        <lane id=":g11_w3_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="716.50,285.50 714.50,285.50 705.50,294.50 705.50,296.50 708.86,296.19 711.61,295.28 713.75,293.75 715.28,291.61 716.19,288.86"/>
    </edge>
    <edge id=":g12_0" function="internal">
        <lane id=":g12_0_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="734.50,371.75 705.50,371.75"/>
    </edge>
    <edge id=":g12_1" function="internal">
        <lane id=":g12_1_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="734.50,371.75 728.49,370.89"/>
    </edge>
    <edge id=":g12_6" function="internal">
        <lane id=":g12_6_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="728.49,370.89 727.39,370.73 722.31,367.69 719.27,362.61 718.25,355.50"/>
    </edge>
    <edge id=":g12_2" function="internal">
        <lane id=":g12_2_0" index="0" disallow="pedestrian" speed="8.33" length="20.56" width="3.50" shape="721.75,355.50 722.55,361.08 724.94,365.06 728.92,367.45 734.50,368.25"/>
    </edge>
    <edge id=":g12_3" function="internal">
        <lane id=":g12_3_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="721.75,355.50 720.73,362.61 717.69,367.69 712.61,370.73 705.50,371.75"/>
    </edge>
    <edge id=":g12_4" function="internal">
        <lane id=":g12_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="705.50,368.25 711.08,367.45 715.06,365.06 717.45,361.08 717.68,359.50"/>
    </edge>
    <edge id=":g12_5" function="internal">
        <lane id=":g12_5_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="705.50,368.25 734.50,368.25"/>
    </edge>
    <edge id=":g12_7" function="internal">
        <lane id=":g12_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="717.68,359.50 718.25,355.50"/>
    </edge>
    <edge id=":g12_c0" function="crossing" crossingEdges="g12_g22 g22_g12">
        <lane id=":g12_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="732.50,366.50 732.50,373.50" outlineShape="734.50,366.50 734.50,373.50 730.50,373.50 730.50,365.98 731.14,366.19"/>
    </edge>
    <edge id=":g12_c1" function="crossing" crossingEdges="g12_g11 g11_g12">
        <lane id=":g12_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="716.50,357.50 723.50,357.50" outlineShape="716.50,355.50 723.50,355.50 723.81,358.86 724.02,359.50 715.98,359.50 716.19,358.86"/>
    </edge>
    <edge id=":g12_c2" function="crossing" crossingEdges="g12_g02 g02_g12">
        <lane id=":g12_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="707.50,373.50 707.50,366.50" outlineShape="705.50,373.50 705.50,366.50 708.86,366.19 709.50,365.98 709.50,373.50"/>
    </edge>
    <edge id=":g12_w0" function="walkingarea">
        <lane id=":g12_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="709.50,373.50 705.50,373.50 705.50,375.50 734.50,375.50 734.50,373.50 730.50,373.50"/>
    </edge>
    <edge id=":g12_w1" function="walkingarea">
        <lane id=":g12_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="734.50,366.50 734.50,364.50 725.50,355.50 723.50,355.50 723.81,358.86 724.72,361.61 726.25,363.75 728.39,365.28 731.14,366.19"/>
    </edge>
    <edge id=":g12_w2" function="walkingarea">
        <lane id=":g12_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="716.50,355.50 714.50,355.50 705.50,364.50 705.50,366.50 708.86,366.19 711.61,365.28 713.75,363.75 715.28,361.61 716.19,358.86"/>
    </edge>
    <edge id=":g20_0" function="internal">
        <lane id=":g20_0_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="788.25,244.50 787.45,238.92 785.06,234.94 781.08,232.55 779.50,232.32"/>
    </edge>
    <edge id=":g20_1" function="internal">
        <lane id=":g20_1_0" index="0" disallow="pedestrian bicycle" speed="10.19" length="3.02" width="3.50" shape="788.25,244.50 788.68,241.51"/>
    </edge>
    <edge id=":g20_4" function="internal">
        <lane id=":g20_4_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="779.50,232.32 775.50,231.75"/>
    </edge>
    <edge id=":g20_5" function="internal">
        <lane id=":g20_5_0" index="0" disallow="pedestrian bicycle" speed="10.19" length="22.68" width="3.50" shape="788.68,241.51 789.27,237.42 792.35,232.64 797.47,230.16 804.64,229.99"/>
    </edge>
    <edge id=":g20_2" function="internal">
        <lane id=":g20_2_0" index="0" disallow="pedestrian bicycle" speed="11.11" length="29.21" width="3.50" shape="775.50,228.25 783.57,228.44 791.96,228.90 799.40,229.47 804.64,229.99"/>
    </edge>
    <edge id=":g20_3" function="internal">
        <lane id=":g20_3_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="775.50,228.25 782.61,229.27 787.69,232.31 790.73,237.39 791.75,244.50"/>
    </edge>
    <edge id=":g20_c0" function="crossing" crossingEdges="g20_g21 g21_g20">
        <lane id=":g20_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="793.50,242.50 786.50,242.50" outlineShape="793.50,244.50 786.50,244.50 786.19,241.14 785.98,240.50 793.78,240.50"/>
    </edge>
    <edge id=":g20_c1" function="crossing" crossingEdges="g20_a_on">
        <lane id=":g20_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="802.87,228.02 802.45,231.49" outlineShape="804.85,228.26 804.44,231.73 801.09,231.72 800.38,231.94 800.88,227.79"/>
    </edge>
    <edge id=":g20_c2" function="crossing" crossingEdges="g20_g10 g10_g20">
        <lane id=":g20_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="777.50,233.50 777.50,226.50" outlineShape="775.50,233.60 775.50,226.40 779.50,226.51 779.50,234.02 778.86,233.81"/>
    </edge>
    <edge id=":g20_w0" function="walkingarea">
        <lane id=":g20_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="775.50,233.50 775.50,235.50 784.50,244.50 786.50,244.50 786.19,241.14 785.28,238.39 783.75,236.25 781.61,234.72 778.86,233.81"/>
    </edge>
    <edge id=":g20_w1" function="walkingarea">
        <lane id=":g20_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.56" width="4.00" shape="793.50,244.50 795.50,244.50 804.44,231.73 801.09,231.72 798.36,232.57 796.23,234.27 794.72,236.82 793.80,240.23"/>
    </edge>
    <edge id=":g20_w2" function="walkingarea">
        <lane id=":g20_w2_0" index="0" allow="pedestrian" speed="2.78" length="18.38" width="4.00" shape="804.85,228.26 805.09,226.27 800.15,225.73 795.23,225.28 790.32,224.94 785.41,224.69 780.47,224.55 775.50,224.50 775.50,226.50 781.77,226.51 786.40,226.57 790.22,226.72 794.02,227.02 798.63,227.52"/>
    </edge>
    <edge id=":g21_0" function="internal">
        <lane id=":g21_0_0" index="0" disallow="pedestrian" speed="8.33" length="16.52" width="3.50" shape="788.25,314.50 787.45,308.92 785.06,304.94 781.08,302.55 779.50,302.32"/>
    </edge>
    <edge id=":g21_1" function="internal">
        <lane id=":g21_1_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="788.25,314.50 788.25,285.50"/>
    </edge>
    <edge id=":g21_6" function="internal">
        <lane id=":g21_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="779.50,302.32 775.50,301.75"/>
    </edge>
    <edge id=":g21_2" function="internal">
        <lane id=":g21_2_0" index="0" disallow="pedestrian" speed="8.33" length="29.00" width="3.50" shape="791.75,285.50 791.75,314.50"/>
    </edge>
    <edge id=":g21_3" function="internal">
        <lane id=":g21_3_0" index="0" disallow="pedestrian" speed="8.33" length="6.07" width="3.50" shape="791.75,285.50 790.89,291.51"/>
    </edge>
    <edge id=":g21_7" function="internal">
        <lane id=":g21_7_0" index="0" disallow="pedestrian" speed="8.33" length="20.13" width="3.50" shape="790.89,291.51 790.73,292.61 787.69,297.69 782.61,300.73 775.50,301.75"/>
    </edge>
    <edge id=":g21_4" function="internal">
        <lane id=":g21_4_0" index="0" disallow="pedestrian" speed="8.33" length="20.56" width="3.50" shape="775.50,298.25 781.08,297.45 785.06,295.06 787.45,291.08 788.25,285.50"/>
    </edge>
    <edge id=":g21_5" function="internal">
        <lane id=":g21_5_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="775.50,298.25 782.61,299.27 787.69,302.31 790.73,307.39 791.75,314.50"/>
    </edge>
    <edge id=":g21_c0" function="crossing" crossingEdges="g21_g22 g22_g21">
        <lane id=":g21_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="793.50,312.50 786.50,312.50" outlineShape="793.50,314.50 786.50,314.50 786.19,311.14 785.98,310.50 793.50,310.50"/>
    </edge>
    <edge id=":g21_c1" function="crossing" crossingEdges="g21_g20 g20_g21">
        <lane id=":g21_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="786.50,287.50 793.50,287.50" outlineShape="786.50,285.50 793.50,285.50 793.50,289.50 785.98,289.50 786.19,288.86"/>
    </edge>
    <edge id=":g21_c2" function="crossing" crossingEdges="g21_g11 g11_g21">
        <lane id=":g21_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="777.50,303.50 777.50,296.50" outlineShape="775.50,303.50 775.50,296.50 778.86,296.19 779.50,295.98 779.50,304.02 778.86,303.81"/>
    </edge>
    <edge id=":g21_w0" function="walkingarea">
        <lane id=":g21_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="775.50,303.50 775.50,305.50 784.50,314.50 786.50,314.50 786.19,311.14 785.28,308.39 783.75,306.25 781.61,304.72 778.86,303.81"/>
    </edge>
    <edge id=":g21_w1" function="walkingarea">
        <lane id=":g21_w1_0" index="0" allow="pedestrian" speed="2.78" length="18.75" width="4.00" shape="793.50,310.50 793.50,314.50 795.50,314.50 795.50,285.50 793.50,285.50 793.50,289.50"/>
    </edge>
    <edge id=":g21_w2" function="walkingarea">
        <lane id=":g21_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="786.50,285.50 784.50,285.50 775.50,294.50 775.50,296.50 778.86,296.19 781.61,295.28 783.75,293.75 785.28,291.61 786.19,288.86"/>
    </edge>
    <edge id=":g22_0" function="internal">
        <lane id=":g22_0_0" index="0" disallow="pedestrian bicycle" speed="9.72" length="44.91" width="3.50" shape="788.25,411.81 787.45,394.29 785.06,381.77 781.08,374.25 775.50,371.75"/>
    </edge>
    <edge id=":g22_1" function="internal">
        <lane id=":g22_1_0" index="0" disallow="pedestrian bicycle" speed="9.72" length="56.31" width="3.50" shape="788.25,411.81 788.25,355.50"/>
    </edge>
    <edge id=":g22_2" function="internal">
        <lane id=":g22_2_0" index="0" disallow="pedestrian bicycle" speed="9.72" length="56.31" width="3.50" shape="791.75,355.50 791.75,411.81"/>
    </edge>
    <edge id=":g22_3" function="internal">
        <lane id=":g22_3_0" index="0" disallow="pedestrian" speed="8.33" length="26.21" width="3.50" shape="791.75,355.50 790.73,362.61 787.69,367.69 782.61,370.73 775.50,371.75"/>
    </edge>
    <edge id=":g22_4" function="internal">
        <lane id=":g22_4_0" index="0" disallow="pedestrian" speed="8.33" length="20.56" width="3.50" shape="775.50,368.25 781.08,367.45 785.06,365.06 787.45,361.08 788.25,355.50"/>
    </edge>
    <edge id=":g22_5" function="internal">
        <lane id=":g22_5_0" index="0" disallow="pedestrian bicycle" speed="9.72" length="50.27" width="3.50" shape="775.50,368.25 782.61,370.97 787.69,379.14 790.73,392.75 791.75,411.81"/>
    </edge>
    <edge id=":g22_6" function="internal">
        <lane id=":g22_6_0" index="0" disallow="pedestrian bicycle" speed="11.11" length="39.40" width="3.50" shape="783.81,411.58 784.88,394.15 783.85,381.71 780.73,374.24 779.50,373.65"/>
    </edge>
    <edge id=":g22_7" function="internal">
        <lane id=":g22_7_0" index="0" disallow="pedestrian bicycle" speed="11.11" length="56.26" width="3.50" shape="783.81,411.58 784.72,402.12 786.23,385.42 787.63,367.78 788.25,355.50"/>
    </edge>
    <edge id=":g22_8" function="internal">
        <lane id=":g22_8_0" index="0" disallow="pedestrian bicycle" speed="5.20" length="11.19" width="3.50" shape="783.81,411.58 785.24,409.14 787.95,408.39 790.57,409.30 791.75,411.81"/>
    </edge>
    <edge id=":g22_9" function="internal">
        <lane id=":g22_9_0" index="0" disallow="pedestrian bicycle" speed="11.11" length="4.43" width="3.50" shape="779.50,373.65 775.50,371.75"/>
    </edge>
    <edge id=":g22_c0" function="crossing" crossingEdges="g22_o1 o1_g22">
        <lane id=":g22_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="793.50,409.82,0.20 786.50,409.82,0.20" outlineShape="793.50,411.82,0.20 786.50,411.82,0.20 786.50,407.82,0.20 786.50,411.82,0.20 786.50,407.82,0.20 793.50,407.82,0.20"/>
    </edge>
    <edge id=":g22_c1" function="crossing" crossingEdges="g22_g21 g21_g22">
        <lane id=":g22_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="786.50,357.50 793.50,357.50" outlineShape="786.50,355.50 793.50,355.50 793.50,359.50 785.98,359.50 786.19,358.86"/>
    </edge>
    <edge id=":g22_c2" function="crossing" crossingEdges="g22_g12 g12_g22">
        <lane id=":g22_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="777.50,373.50 777.50,366.50" outlineShape="775.50,373.50 775.50,366.50 778.86,366.19 779.50,365.98 779.50,375.74 778.63,374.55"/>
    </edge>
    <edge id=":g22_c3" function="crossing" crossingEdges="a_off_g22">
        <lane id=":g22_c3_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="785.76,409.77 782.28,409.40" outlineShape="785.55,411.76 782.07,411.39 782.39,407.40 785.97,407.78 785.66,411.77,0.02 785.55,411.76 785.97,407.80"/>
    </edge>
    <edge id=":g22_w0" function="walkingarea">
        <lane id=":g22_w0_0" index="0" allow="pedestrian" speed="2.78" length="36.30" width="4.00" shape="793.50,407.82,0.20 793.50,411.82,0.20 795.50,355.50 793.50,355.50 793.50,359.50"/>
    </edge>
    <edge id=":g22_w1" function="walkingarea">
        <lane id=":g22_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.76" width="4.00" shape="786.50,355.50 784.50,355.50 775.50,364.50 775.50,366.50 778.86,366.19 781.61,365.28 783.75,363.75 785.28,361.61 786.19,358.86"/>
    </edge>
    <edge id=":g22_w2" function="walkingarea">
        <lane id=":g22_w2_0" index="0" allow="pedestrian" speed="2.78" length="24.67" width="4.00" shape="775.50,373.50 775.50,375.50 782.07,411.39 783.01,399.81 783.13,390.34 782.44,382.97 780.94,377.71 778.63,374.55"/>
    </edge>
    <edge id=":g22_w3" function="walkingarea">
        <lane id=":g22_w3_0" index="0" allow="pedestrian" speed="2.78" length="0.74" width="4.00" shape="786.50,407.82,0.20 786.50,411.82,0.20 785.55,411.76 785.97,407.78"/>
    </edge>
    <edge id=":o1_0" function="internal">
        <lane id=":o1_0_0" index="0" disallow="pedestrian bicycle" speed="13.82" length="26.04" width="3.50" shape="801.10,581.37 795.65,585.79 789.88,588.47 783.78,589.42 777.34,588.64"/>
    </edge>
    <edge id=":o1_1" function="internal">
        <lane id=":o1_1_0" index="0" disallow="pedestrian bicycle" speed="7.85" length="21.63" width="3.50" shape="801.10,581.37 795.48,585.95 791.46,586.83 789.05,584.01 788.25,577.50"/>
    </edge>
    <edge id=":o1_2" function="internal">
        <lane id=":o1_2_0" index="0" disallow="pedestrian bicycle" speed="9.13" length="22.19" width="3.50" shape="791.75,577.50 790.85,583.72 788.15,587.66 783.65,589.29 777.34,588.64"/>
    </edge>

    <edge id="a_merge_ae2" from="a_merge" to="ae2" priority="5" shape="796.04,134.15 777.18,126.60 757.60,121.18 737.54,117.97 717.25,117.01 696.97,118.29 676.97,121.82 657.48,127.55 638.74,135.39 620.99,145.27 604.44,157.05 589.30,170.60">
        <lane id="a_merge_ae2_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="208.27" width="3.50" shape="784.37,138.90 774.38,134.90 755.74,129.74 736.64,126.69 717.32,125.77 698.01,126.99 678.97,130.35 660.41,135.81 642.57,143.27 625.67,152.68 609.91,163.90 595.35,176.93"/>
        <lane id="a_merge_ae2_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="208.27" width="3.50" shape="785.67,135.65 775.50,131.58 756.48,126.32 737.00,123.20 717.29,122.27 697.59,123.51 678.17,126.94 659.24,132.51 641.04,140.12 623.80,149.72 607.72,161.16 593.02,174.32"/>
        <lane id="a_merge_ae2_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="208.27" width="3.50" shape="786.97,132.40 776.62,128.26 757.23,122.89 737.36,119.71 717.26,118.76 697.18,120.03 677.37,123.53 658.07,129.20 639.51,136.97 621.93,146.75 605.53,158.42 590.68,171.71"/>
    </edge>
    <edge id="a_off_a_on" from="a_off" to="a_on" priority="5" shape="766.06,476.76 784.81,470.64 802.78,462.54 819.78,452.55 835.61,440.79 850.08,427.39 863.02,412.52 874.29,396.34 883.75,379.04 891.30,360.82 896.84,341.90 900.31,322.49 901.68,302.82 900.92,283.11 898.04,263.61 893.09,244.52 886.11,226.08 877.18,208.50">
        <lane id="a_off_a_on_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="295.97" width="3.50" shape="781.78,462.41 798.75,454.76 814.94,445.24 830.01,434.05 843.79,421.29 856.11,407.13 866.84,391.73 875.85,375.26 883.04,357.91 888.31,339.89 891.61,321.41 892.92,302.68 892.19,283.92 889.45,265.35 884.74,247.17 878.09,229.62 874.26,222.06"/>
        <lane id="a_off_a_on_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="295.97" width="3.50" shape="782.87,465.75 800.36,457.87 816.88,448.17 832.25,436.75 846.31,423.73 858.87,409.29 869.82,393.57 879.01,376.77 886.34,359.07 891.72,340.70 895.09,321.84 896.42,302.74 895.68,283.60 892.89,264.66 888.08,246.11 881.30,228.20 877.38,220.48"/>
        <lane id="a_off_a_on_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="295.97" width="3.50" shape="783.96,469.08 784.18,469.01 801.97,460.98 818.81,451.09 834.49,439.44 848.82,426.17 861.64,411.44 872.80,395.42 882.17,378.28 889.65,360.24 895.13,341.50 898.57,322.27 899.93,302.79 899.17,283.27 896.32,263.96 891.42,245.05 884.51,226.79 880.50,218.89"/>
    </edge>
    <edge id="a_off_g22" from="a_off" to="g22" priority="2" shape="766.06,476.76 782.00,445.00 790.00,370.00">
        <lane id="a_off_g22_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="44.55" width="3.50" shape="775.16,454.72 780.29,444.50 783.81,411.58"/>
    </edge>
    <edge id="a_on_a_merge" from="a_on" to="a_merge" priority="5" shape="877.18,208.50 864.85,189.87 850.34,172.88 833.87,157.78 815.68,144.81 796.04,134.15">
        <lane id="a_on_a_merge_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="87.55" width="3.50" shape="860.47,205.44 855.05,197.26 841.51,181.40 826.15,167.32 809.18,155.22 798.08,149.19"/>
        <lane id="a_on_a_merge_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="87.55" width="3.50" shape="863.39,203.51 857.85,195.15 844.03,178.97 828.35,164.59 811.04,152.25 799.75,146.12"/>
        <lane id="a_on_a_merge_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="87.55" width="3.50" shape="866.30,201.58 860.65,193.04 846.56,176.53 830.56,161.87 812.89,149.27 801.42,143.04"/>
        <lane id="a_on_a_merge_3" index="3" disallow="pedestrian bicycle" speed="22.22" length="87.55" width="3.50" shape="869.22,199.65 863.45,190.93 849.08,174.10 832.77,159.14 814.75,146.30 803.09,139.97"/>
    </edge>
    <edge id="ae1_a_off" from="ae1" to="a_off" priority="5" shape="589.30,429.40 603.53,442.22 619.03,453.48 635.62,463.05 653.12,470.85 671.34,476.76 690.07,480.75 709.12,482.75 728.28,482.75 747.33,480.75 766.06,476.76">
        <lane id="ae1_a_off_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="177.32" width="3.50" shape="595.36,423.08 609.04,435.41 623.80,446.13 639.60,455.24 656.26,462.67 673.61,468.30 691.44,472.10 709.58,474.00 727.82,474.00 745.96,472.10 755.43,470.08"/>
        <lane id="ae1_a_off_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="177.32" width="3.50" shape="593.02,425.68 606.84,438.13 621.89,449.07 638.01,458.37 655.00,465.94 672.70,471.68 690.89,475.56 709.39,477.50 728.01,477.50 746.51,475.56 756.16,473.50"/>
        <lane id="ae1_a_off_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="177.32" width="3.50" shape="590.67,428.28 604.63,440.86 619.98,452.01 636.42,461.49 653.75,469.21 671.79,475.07 690.34,479.02 709.21,481.00 728.19,481.00 747.06,479.02 756.89,476.92"/>
    </edge>
    <edge id="ae2_aw1" from="ae2" to="aw1" priority="5" shape="589.30,170.60 564.55,195.35 486.77,273.13,8.00 423.13,336.77,8.00 345.35,414.55 320.60,439.30">
        <lane id="ae2_aw1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="380.29" width="3.50" shape="595.28,176.99 570.74,201.54 492.96,279.32,8.00 429.32,342.96,8.00 351.54,420.74 326.79,445.49"/>
        <lane id="ae2_aw1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="380.29" width="3.50" shape="592.81,174.52 568.26,199.06 490.48,276.84,8.00 426.84,340.48,8.00 349.06,418.26 324.31,443.01"/>
        <lane id="ae2_aw1_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="380.29" width="3.50" shape="590.33,172.04 565.79,196.59 488.01,274.37,8.00 424.37,338.01,8.00 346.59,415.79 321.84,440.54"/>
    </edge>
    <edge id="aw1_aw2" from="aw1" to="aw2" priority="5" shape="320.60,439.30 305.28,453.10 288.59,465.22 270.74,475.53 251.90,483.92 232.29,490.29 212.12,494.57 191.61,496.73 170.99,496.73 150.48,494.57 130.31,490.29 110.70,483.92 91.86,475.53 74.01,465.22 57.32,453.10 42.00,439.30 28.20,423.98 16.08,407.29 5.77,389.44 -2.62,370.60 -8.99,350.99 -13.27,330.82 -15.43,310.31 -15.43,289.69 -13.27,269.18 -8.99,249.01 -2.62,229.40 5.77,210.56 16.08,192.71 28.20,176.02 42.00,160.70 57.32,146.90 74.01,134.78 91.86,124.47 110.70,116.08 130.31,109.71 150.48,105.43 170.99,103.27 191.61,103.27 212.12,105.43 232.29,109.71 251.90,116.08 270.74,124.47 288.59,134.78 305.28,146.90 320.60,160.70">
        <lane id="aw1_aw2_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="952.14" width="3.50" shape="326.46,445.80 310.79,459.91 293.36,472.57 274.72,483.34 255.04,492.10 234.56,498.75 213.49,503.22 192.07,505.48 170.53,505.48 149.11,503.22 128.04,498.75 107.56,492.10 87.88,483.34 69.24,472.57 51.81,459.91 35.80,445.50 21.39,429.49 8.73,412.06 -2.04,393.42 -10.80,373.74 -17.45,353.26 -21.92,332.19 -24.18,310.77 -24.18,289.23 -21.92,267.81 -17.45,246.74 -10.80,226.26 -2.04,206.58 8.73,187.94 21.39,170.51 35.80,154.50 51.81,140.09 69.24,127.43 87.88,116.66 107.56,107.90 128.04,101.25 149.11,96.78 170.53,94.52 192.07,94.52 213.49,96.78 234.56,101.25 255.04,107.90 274.72,116.66 293.36,127.43 310.79,140.09 326.46,154.20"/>
        <lane id="aw1_aw2_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="952.14" width="3.50" shape="324.11,443.20 308.59,457.19 291.45,469.63 273.13,480.21 253.78,488.83 233.65,495.37 212.94,499.76 191.89,501.98 170.71,501.98 149.66,499.76 128.95,495.37 108.82,488.83 89.47,480.21 71.15,469.63 54.01,457.19 38.28,443.02 24.11,427.29 11.67,410.15 1.09,391.83 -7.53,372.48 -14.07,352.35 -18.46,331.64 -20.68,310.59 -20.68,289.41 -18.46,268.36 -14.07,247.65 -7.53,227.52 1.09,208.17 11.67,189.85 24.11,172.71 38.28,156.98 54.01,142.81 71.15,130.37 89.47,119.79 108.82,111.17 128.95,104.63 149.66,100.24 170.71,98.02 191.89,98.02 212.94,100.24 233.65,104.63 253.78,111.17 273.13,119.79 291.45,130.37 308.59,142.81 324.11,156.80"/>
        <lane id="aw1_aw2_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="952.14" width="3.50" shape="321.77,440.60 306.38,454.46 289.54,466.69 271.54,477.09 252.53,485.56 232.74,491.98 212.39,496.30 191.70,498.48 170.90,498.48 150.21,496.30 129.86,491.98 110.07,485.56 91.06,477.09 73.06,466.69 56.22,454.46 40.76,440.54 26.84,425.08 14.61,408.24 4.21,390.24 -4.26,371.23 -10.68,351.44 -15.00,331.09 -17.18,310.40 -17.18,289.60 -15.00,268.91 -10.68,248.56 -4.26,228.77 4.21,209.76 14.61,191.76 26.84,174.92 40.76,159.46 56.22,145.54 73.06,133.31 91.06,122.91 110.07,114.44 129.86,108.02 150.21,103.70 170.90,101.52 191.70,101.52 212.39,103.70 232.74,108.02 252.53,114.44 271.54,122.91 289.54,133.31 306.38,145.54 321.77,159.40"/>
    </edge>
    <edge id="aw2_ae1" from="aw2" to="ae1" priority="5">
        <lane id="aw2_ae1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="379.73" width="3.50" shape="326.79,154.51 595.29,423.02"/>
        <lane id="aw2_ae1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="379.73" width="3.50" shape="324.31,156.99 592.82,425.49"/>
        <lane id="aw2_ae1_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="379.73" width="3.50" shape="321.84,159.46 590.34,427.97"/>
    </edge>
    <edge id="b_merge_be1" from="b_merge" to="be1" priority="5" shape="605.71,461.37 592.07,450.91 579.40,439.30">
        <lane id="b_merge_be1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="26.44" width="3.50" shape="593.73,463.21 586.44,457.62 573.49,445.75"/>
        <lane id="b_merge_be1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="26.44" width="3.50" shape="595.86,460.43 588.69,454.94 575.85,443.17"/>
        <lane id="b_merge_be1_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="26.44" width="3.50" shape="597.99,457.65 590.94,452.25 578.22,440.59"/>
    </edge>
    <edge id="b_off_b_on" from="b_off" to="b_on" priority="5" shape="858.00,439.30 842.68,453.10 825.99,465.22 808.14,475.53 789.30,483.92 769.69,490.29 749.52,494.57 729.01,496.73 708.39,496.73 687.88,494.57 667.71,490.29">
        <lane id="b_off_b_on_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="169.02" width="3.50" shape="846.23,461.33 830.76,472.57 812.12,483.34 792.44,492.10 771.96,498.75 750.89,503.22 729.47,505.48 707.93,505.48 686.51,503.22 684.12,502.72"/>
        <lane id="b_off_b_on_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="169.02" width="3.50" shape="843.88,458.72 828.85,469.63 810.53,480.21 791.18,488.83 771.05,495.37 750.34,499.76 729.29,501.98 708.11,501.98 687.06,499.76 684.85,499.29"/>
        <lane id="b_off_b_on_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="169.02" width="3.50" shape="841.52,456.10 826.94,466.69 808.94,477.09 789.93,485.56 770.14,491.98 749.79,496.30 729.10,498.48 708.30,498.48 687.61,496.30 685.57,495.87"/>
    </edge>
    <edge id="b_off_o1" from="b_off" to="o1" priority="2" shape="858.00,439.30 845.00,500.00 815.00,565.00 790.00,590.00">
        <lane id="b_off_o1_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="129.18" width="3.50" shape="854.08,465.98 846.67,500.56 816.46,566.02 801.10,581.37"/>
    </edge>
    <edge id="b_on_b_merge" from="b_on" to="b_merge" priority="5" shape="667.71,490.29 645.97,483.08 625.20,473.40 605.71,461.37">
        <lane id="b_on_b_merge_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="62.51" width="3.50" acceleration="1" shape="664.45,502.12 641.44,494.48 619.38,484.20 606.49,476.25"/>
        <lane id="b_on_b_merge_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="62.51" width="3.50" shape="665.55,498.79 642.73,491.23 621.04,481.11 608.33,473.27"/>
        <lane id="b_on_b_merge_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="62.51" width="3.50" shape="666.66,495.47 644.03,487.97 622.70,478.03 610.17,470.29"/>
        <lane id="b_on_b_merge_3" index="3" disallow="pedestrian bicycle" speed="22.22" length="62.51" width="3.50" shape="667.76,492.15 645.32,484.71 624.37,474.94 612.01,467.31"/>
    </edge>
    <edge id="be1_bw2" from="be1" to="bw2" priority="5">
        <lane id="be1_bw2_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="379.73" width="3.50" shape="573.21,445.49 304.71,176.98"/>
        <lane id="be1_bw2_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="379.73" width="3.50" shape="575.69,443.01 307.18,174.51"/>
        <lane id="be1_bw2_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="379.73" width="3.50" shape="578.16,440.54 309.66,172.03"/>
    </edge>
    <edge id="be2_b_off" from="be2" to="b_off" priority="5" shape="579.40,160.70 594.72,146.90 611.41,134.78 629.26,124.47 648.10,116.08 667.71,109.71 687.88,105.43 708.39,103.27 729.01,103.27 749.52,105.43 769.69,109.71 789.30,116.08 808.14,124.47 825.99,134.78 842.68,146.90 858.00,160.70 871.80,176.02 883.92,192.71 894.23,210.56 902.62,229.40 908.99,249.01 913.27,269.18 915.43,289.69 915.43,310.31 913.27,330.82 908.99,350.99 902.62,370.60 894.23,389.44 883.92,407.29 871.80,423.98 858.00,439.30">
        <lane id="be2_b_off_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="636.80" width="3.50" shape="573.54,154.20 589.21,140.09 606.64,127.43 625.28,116.66 644.96,107.90 665.44,101.25 686.51,96.78 707.93,94.52 729.47,94.52 750.89,96.78 771.96,101.25 792.44,107.90 812.12,116.66 830.76,127.43 848.19,140.09 864.20,154.50 878.61,170.51 891.27,187.94 902.04,206.58 910.80,226.26 917.45,246.74 921.92,267.81 924.18,289.23 924.18,310.77 921.92,332.19 917.45,353.26 910.80,373.74 902.04,393.42 891.27,412.06 878.61,429.49 863.01,446.81"/>
        <lane id="be2_b_off_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="636.80" width="3.50" shape="575.89,156.80 591.41,142.81 608.55,130.37 626.87,119.79 646.22,111.17 666.35,104.63 687.06,100.24 708.11,98.02 729.29,98.02 750.34,100.24 771.05,104.63 791.18,111.17 810.53,119.79 828.85,130.37 845.99,142.81 861.72,156.98 875.89,172.71 888.33,189.85 898.91,208.17 907.53,227.52 914.07,247.65 918.46,268.36 920.68,289.41 920.68,310.59 918.46,331.64 914.07,352.35 907.53,372.48 898.91,391.83 888.33,410.15 875.89,427.29 860.41,444.47"/>
        <lane id="be2_b_off_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="636.80" width="3.50" shape="578.23,159.40 593.62,145.54 610.46,133.31 628.46,122.91 647.47,114.44 667.26,108.02 687.61,103.70 708.30,101.52 729.10,101.52 749.79,103.70 770.14,108.02 789.93,114.44 808.94,122.91 826.94,133.31 843.78,145.54 859.24,159.46 873.16,174.92 885.39,191.76 895.79,209.76 904.26,228.77 910.68,248.56 915.00,268.91 917.18,289.60 917.18,310.40 915.00,331.09 910.68,351.44 904.26,371.23 895.79,390.24 885.39,408.24 873.16,425.08 857.81,442.13"/>
    </edge>
    <edge id="bw1_be2" from="bw1" to="be2" priority="5" shape="310.70,429.40 335.45,404.65 413.23,326.87,8.00 476.87,263.23,8.00 554.65,185.45 579.40,160.70">
        <lane id="bw1_be2_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="380.31" width="3.50" shape="304.71,423.02 329.26,398.46 407.04,320.68,8.00 470.68,257.04,8.00 548.46,179.26 573.21,154.51"/>
        <lane id="bw1_be2_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="380.31" width="3.50" shape="307.18,425.49 331.74,400.94 409.52,323.16,8.00 473.16,259.52,8.00 550.94,181.74 575.69,156.99"/>
        <lane id="bw1_be2_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="380.31" width="3.50" shape="309.66,427.97 334.21,403.41 411.99,325.63,8.00 475.63,261.99,8.00 553.41,184.21 578.16,159.46"/>
    </edge>
    <edge id="bw2_bw1" from="bw2" to="bw1" priority="5" shape="310.70,170.60 296.47,157.78 280.97,146.52 264.38,136.95 246.88,129.15 228.66,123.24 209.93,119.25 190.88,117.25 171.72,117.25 152.67,119.25 133.94,123.24 115.72,129.15 98.22,136.95 81.63,146.52 66.13,157.78 51.90,170.60 39.08,184.83 27.82,200.33 18.25,216.92 10.45,234.42 4.54,252.64 0.55,271.37 -1.45,290.42 -1.45,309.58 0.55,328.63 4.54,347.36 10.45,365.58 18.25,383.08 27.82,399.67 39.08,415.17 51.90,429.40 66.13,442.22 81.63,453.48 98.22,463.05 115.72,470.85 133.94,476.76 152.67,480.75 171.72,482.75 190.88,482.75 209.93,480.75 228.66,476.76 246.88,470.85 264.38,463.05 280.97,453.48 296.47,442.22 310.70,429.40">
        <lane id="bw2_bw1_0" index="0" disallow="pedestrian bicycle" speed="22.22" length="837.22" width="3.50" shape="304.64,176.92 290.96,164.59 276.20,153.87 260.40,144.76 243.74,137.33 226.39,131.70 208.56,127.90 190.42,126.00 172.18,126.00 154.04,127.90 136.21,131.70 118.86,137.33 102.20,144.76 86.40,153.87 71.64,164.59 58.10,176.80 45.89,190.34 35.17,205.10 26.06,220.90 18.63,237.56 13.00,254.91 9.20,272.74 7.30,290.88 7.30,309.12 9.20,327.26 13.00,345.09 18.63,362.44 26.06,379.10 35.17,394.90 45.89,409.66 58.10,423.20 71.64,435.41 86.40,446.13 102.20,455.24 118.86,462.67 136.21,468.30 154.04,472.10 172.18,474.00 190.42,474.00 208.56,472.10 226.39,468.30 243.74,462.67 260.40,455.24 276.20,446.13 290.96,435.41 304.64,423.08"/>
        <lane id="bw2_bw1_1" index="1" disallow="pedestrian bicycle" speed="22.22" length="837.22" width="3.50" shape="306.98,174.32 293.16,161.87 278.11,150.93 261.99,141.63 245.00,134.06 227.30,128.32 209.11,124.44 190.61,122.50 171.99,122.50 153.49,124.44 135.30,128.32 117.60,134.06 100.61,141.63 84.49,150.93 69.44,161.87 55.62,174.32 43.17,188.14 32.23,203.19 22.93,219.31 15.36,236.30 9.62,254.00 5.74,272.19 3.80,290.69 3.80,309.31 5.74,327.81 9.62,346.00 15.36,363.70 22.93,380.69 32.23,396.81 43.17,411.86 55.62,425.68 69.44,438.13 84.49,449.07 100.61,458.37 117.60,465.94 135.30,471.68 153.49,475.56 171.99,477.50 190.61,477.50 209.11,475.56 227.30,471.68 245.00,465.94 261.99,458.37 278.11,449.07 293.16,438.13 306.98,425.68"/>
        <lane id="bw2_bw1_2" index="2" disallow="pedestrian bicycle" speed="22.22" length="837.22" width="3.50" shape="309.33,171.72 295.37,159.14 280.02,147.99 263.58,138.51 246.25,130.79 228.21,124.93 209.66,120.98 190.79,119.00 171.81,119.00 152.94,120.98 134.39,124.93 116.35,130.79 99.02,138.51 82.58,147.99 67.23,159.14 53.14,171.84 40.44,185.93 29.29,201.28 19.81,217.72 12.09,235.05 6.23,253.09 2.28,271.64 0.30,290.51 0.30,309.49 2.28,328.36 6.23,346.91 12.09,364.95 19.81,382.28 29.29,398.72 40.44,414.07 53.14,428.16 67.23,440.86 82.58,452.01 99.02,461.49 116.35,469.21 134.39,475.07 152.94,479.02 171.81,481.00 190.79,481.00 209.66,479.02 228.21,475.07 246.25,469.21 263.58,461.49 280.02,452.01 295.37,440.86 309.33,428.28"/>
    </edge>
    <edge id="g00.g01.g10" from="g00.g01" to="g00.g10" priority="1" shape="650.00,244.00 650.27,241.27 651.07,238.64 652.36,236.22 654.10,234.10 656.22,232.36 658.64,231.07 661.27,230.27 664.00,230.00">
        <lane id="g00.g01.g10_0" index="0" allow="pedestrian" speed="7.59" length="25.72" width="2.00" shape="645.55,243.29 645.84,240.39 646.89,236.91 648.60,233.71 650.90,230.90 653.71,228.60 656.91,226.89 660.39,225.84 663.29,225.55"/>
        <lane id="g00.g01.g10_1" index="1" disallow="pedestrian" speed="7.59" length="25.72" width="3.50" shape="648.29,243.56 648.55,240.93 649.45,237.97 650.90,235.24 652.86,232.86 655.24,230.90 657.97,229.45 660.93,228.55 663.56,228.29"/>
    </edge>
    <edge id="g00.g10.g01" from="g00.g10" to="g00.g01" priority="1" shape="664.00,230.00 661.27,230.27 658.64,231.07 656.22,232.36 654.10,234.10 652.36,236.22 651.07,238.64 650.27,241.27 650.00,244.00">
        <lane id="g00.g10.g01_0" index="0" allow="pedestrian" speed="7.59" length="17.11" width="2.00" shape="664.17,234.50 662.15,234.70 660.37,235.25 658.73,236.12 657.30,237.30 656.12,238.73 655.25,240.37 654.70,242.15 654.50,244.17"/>
        <lane id="g00.g10.g01_1" index="1" disallow="pedestrian" speed="7.59" length="17.11" width="3.50" shape="663.90,231.77 661.61,231.99 659.31,232.69 657.20,233.82 655.34,235.34 653.82,237.20 652.69,239.31 651.99,241.61 651.77,243.90"/>
    </edge>
    <edge id="g00_g01" from="g00.g01" to="g01" priority="1">
        <lane id="g00_g01_0" index="0" allow="pedestrian" speed="8.33" length="41.23" width="2.00" shape="654.50,244.27 654.50,285.50"/>
        <lane id="g00_g01_1" index="1" disallow="pedestrian" speed="8.33" length="41.23" width="3.50" shape="651.75,244.27 651.75,285.50"/>
    </edge>
    <edge id="g00_g10" from="g00.g10" to="g10" priority="1">
        <lane id="g00_g10_0" index="0" allow="pedestrian" speed="8.33" length="41.23" width="2.00" shape="664.27,225.50 705.50,225.50"/>
        <lane id="g00_g10_1" index="1" disallow="pedestrian" speed="8.33" length="41.23" width="3.50" shape="664.27,228.25 705.50,228.25"/>
    </edge>
    <edge id="g01_g00" from="g01" to="g00.g01" priority="1">
        <lane id="g01_g00_0" index="0" allow="pedestrian" speed="8.33" length="41.23" width="2.00" shape="645.50,285.50 645.50,244.27"/>
        <lane id="g01_g00_1" index="1" disallow="pedestrian" speed="8.33" length="41.23" width="3.50" shape="648.25,285.50 648.25,244.27"/>
    </edge>
    <edge id="g01_g02" from="g01" to="g02.g01" priority="1">
        <lane id="g01_g02_0" index="0" allow="pedestrian" speed="8.33" length="41.23" width="2.00" shape="654.50,314.50 654.50,355.73"/>
        <lane id="g01_g02_1" index="1" disallow="pedestrian" speed="8.33" length="41.23" width="3.50" shape="651.75,314.50 651.75,355.73"/>
    </edge>
    <edge id="g01_g11" from="g01" to="g11" priority="1">
        <lane id="g01_g11_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="664.50,295.50 705.50,295.50"/>
        <lane id="g01_g11_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="664.50,298.25 705.50,298.25"/>
    </edge>
    <edge id="g02.g01.g12" from="g02.g01" to="g02.g12" priority="1" shape="650.00,356.00 650.27,358.73 651.07,361.36 652.36,363.78 654.10,365.90 656.22,367.64 658.64,368.93 661.27,369.73 664.00,370.00">
        <lane id="g02.g01.g12_0" index="0" allow="pedestrian" speed="7.59" length="17.11" width="2.00" shape="654.50,355.83 654.70,357.85 655.25,359.63 656.12,361.27 657.30,362.70 658.73,363.88 660.37,364.75 662.15,365.30 664.17,365.50"/>
        <lane id="g02.g01.g12_1" index="1" disallow="pedestrian" speed="7.59" length="17.11" width="3.50" shape="651.77,356.10 651.99,358.39 652.69,360.69 653.82,362.80 655.34,364.66 657.20,366.18 659.31,367.31 661.61,368.01 663.90,368.23"/>
    </edge>
    <edge id="g02.g12.g01" from="g02.g12" to="g02.g01" priority="1" shape="664.00,370.00 661.27,369.73 658.64,368.93 656.22,367.64 654.10,365.90 652.36,363.78 651.07,361.36 650.27,358.73 650.00,356.00">
        <lane id="g02.g12.g01_0" index="0" allow="pedestrian" speed="7.59" length="25.72" width="2.00" shape="663.29,374.45 660.39,374.16 656.91,373.11 653.71,371.40 650.90,369.10 648.60,366.29 646.89,363.09 645.84,359.61 645.55,356.71"/>
        <lane id="g02.g12.g01_1" index="1" disallow="pedestrian" speed="7.59" length="25.72" width="3.50" shape="663.56,371.71 660.93,371.45 657.97,370.55 655.24,369.10 652.86,367.14 650.90,364.76 649.45,362.03 648.55,359.07 648.29,356.44"/>
    </edge>
    <edge id="g02_g01" from="g02.g01" to="g01" priority="1">
        <lane id="g02_g01_0" index="0" allow="pedestrian" speed="8.33" length="41.23" width="2.00" shape="645.50,355.73 645.50,314.50"/>
        <lane id="g02_g01_1" index="1" disallow="pedestrian" speed="8.33" length="41.23" width="3.50" shape="648.25,355.73 648.25,314.50"/>
    </edge>
    <edge id="g02_g12" from="g02.g12" to="g12" priority="1">
        <lane id="g02_g12_0" index="0" allow="pedestrian" speed="8.33" length="41.23" width="2.00" shape="664.27,365.50 705.50,365.50"/>
        <lane id="g02_g12_1" index="1" disallow="pedestrian" speed="8.33" length="41.23" width="3.50" shape="664.27,368.25 705.50,368.25"/>
    </edge>
    <edge id="g10_g00" from="g10" to="g00.g10" priority="1">
        <lane id="g10_g00_0" index="0" allow="pedestrian" speed="8.33" length="41.23" width="2.00" shape="705.50,234.50 664.27,234.50"/>
        <lane id="g10_g00_1" index="1" disallow="pedestrian" speed="8.33" length="41.23" width="3.50" shape="705.50,231.75 664.27,231.75"/>
    </edge>
    <edge id="g10_g11" from="g10" to="g11" priority="1">
        <lane id="g10_g11_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="724.50,244.50 724.50,285.50"/>
        <lane id="g10_g11_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="721.75,244.50 721.75,285.50"/>
    </edge>
    <edge id="g10_g20" from="g10" to="g20" priority="1">
        <lane id="g10_g20_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="734.50,225.50 775.50,225.50"/>
        <lane id="g10_g20_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="734.50,228.25 775.50,228.25"/>
    </edge>
    <edge id="g11_g01" from="g11" to="g01" priority="1">
        <lane id="g11_g01_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="705.50,304.50 664.50,304.50"/>
        <lane id="g11_g01_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="705.50,301.75 664.50,301.75"/>
    </edge>
    <edge id="g11_g10" from="g11" to="g10" priority="1">
        <lane id="g11_g10_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="715.50,285.50 715.50,244.50"/>
        <lane id="g11_g10_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="718.25,285.50 718.25,244.50"/>
    </edge>
    <edge id="g11_g12" from="g11" to="g12" priority="1">
        <lane id="g11_g12_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="724.50,314.50 724.50,355.50"/>
        <lane id="g11_g12_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="721.75,314.50 721.75,355.50"/>
    </edge>
    <edge id="g11_g21" from="g11" to="g21" priority="1">
        <lane id="g11_g21_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="734.50,295.50 775.50,295.50"/>
        <lane id="g11_g21_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="734.50,298.25 775.50,298.25"/>
    </edge>
    <edge id="g12_g02" from="g12" to="g02.g12" priority="1">
        <lane id="g12_g02_0" index="0" allow="pedestrian" speed="8.33" length="41.23" width="2.00" shape="705.50,374.50 664.27,374.50"/>
        <lane id="g12_g02_1" index="1" disallow="pedestrian" speed="8.33" length="41.23" width="3.50" shape="705.50,371.75 664.27,371.75"/>
    </edge>
    <edge id="g12_g11" from="g12" to="g11" priority="1">
        <lane id="g12_g11_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="715.50,355.50 715.50,314.50"/>
        <lane id="g12_g11_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="718.25,355.50 718.25,314.50"/>
    </edge>
    <edge id="g12_g22" from="g12" to="g22" priority="1">
        <lane id="g12_g22_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="734.50,365.50 775.50,365.50"/>
        <lane id="g12_g22_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="734.50,368.25 775.50,368.25"/>
    </edge>
    <edge id="g20_a_on" from="g20" to="a_on" priority="2" shape="790.00,230.00 840.00,236.00 877.18,208.50">
        <lane id="g20_a_on_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="57.84" width="3.50" shape="804.64,229.99 839.52,234.18 857.78,220.67"/>
    </edge>
    <edge id="g20_g10" from="g20" to="g10" priority="1">
        <lane id="g20_g10_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="775.50,234.50 734.50,234.50"/>
        <lane id="g20_g10_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="775.50,231.75 734.50,231.75"/>
    </edge>
    <edge id="g20_g21" from="g20" to="g21" priority="1">
        <lane id="g20_g21_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="794.50,244.50 794.50,285.50"/>
        <lane id="g20_g21_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="791.75,244.50 791.75,285.50"/>
    </edge>
    <edge id="g21_g11" from="g21" to="g11" priority="1">
        <lane id="g21_g11_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="775.50,304.50 734.50,304.50"/>
        <lane id="g21_g11_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="775.50,301.75 734.50,301.75"/>
    </edge>
    <edge id="g21_g20" from="g21" to="g20" priority="1">
        <lane id="g21_g20_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="785.50,285.50 785.50,244.50"/>
        <lane id="g21_g20_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="788.25,285.50 788.25,244.50"/>
    </edge>
    <edge id="g21_g22" from="g21" to="g22" priority="1">
        <lane id="g21_g22_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="794.50,314.50 794.50,355.50"/>
        <lane id="g21_g22_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="791.75,314.50 791.75,355.50"/>
    </edge>
    <edge id="g22_g12" from="g22" to="g12" priority="1">
        <lane id="g22_g12_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="775.50,374.50 734.50,374.50"/>
        <lane id="g22_g12_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="775.50,371.75 734.50,371.75"/>
    </edge>
    <edge id="g22_g21" from="g22" to="g21" priority="1">
        <lane id="g22_g21_0" index="0" allow="pedestrian" speed="8.33" length="41.00" width="2.00" shape="785.50,355.50 785.50,314.50"/>
        <lane id="g22_g21_1" index="1" disallow="pedestrian" speed="8.33" length="41.00" width="3.50" shape="788.25,355.50 788.25,314.50"/>
    </edge>
    <edge id="g22_o1" from="g22" to="o1" priority="2" shape="790.00,370.00 790.00,440.00,-2.82 790.00,471.81,-6.00 790.00,525.00,-6.00 790.00,550.00 790.00,590.00">
        <lane id="g22_o1_0" index="0" disallow="pedestrian bicycle" speed="11.11" length="166.70" width="3.50" shape="791.75,411.81 791.75,440.00,-2.82 791.75,471.81,-6.00 791.75,525.00,-6.00 791.75,550.00 791.75,577.50"/>
    </edge>
    <edge id="o1_b_on" from="o1" to="b_on" priority="2" shape="790.00,590.00 750.00,580.00 700.00,545.00 667.71,490.29">
        <lane id="o1_b_on_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="128.31" width="3.50" shape="777.34,588.64 749.26,581.62 698.69,546.22 679.56,513.81"/>
    </edge>
    <edge id="o1_g22" from="o1" to="g22" priority="2" shape="790.00,590.00 790.00,550.00 790.00,525.00,-6.00 790.00,471.81,-6.00 790.00,440.00,-2.82 790.00,370.00">
        <lane id="o1_g22_0" index="0" disallow="pedestrian bicycle" speed="11.11" length="166.70" width="3.50" shape="788.25,577.50 788.25,550.00 788.25,525.00,-6.00 788.25,471.81,-6.00 788.25,440.00,-2.82 788.25,411.81"/>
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

    <junction id="a_merge" type="priority" x="796.04" y="134.15" incLanes="a_on_a_merge_0 a_on_a_merge_1 a_on_a_merge_2 a_on_a_merge_3" intLanes=":a_merge_0_0 :a_merge_0_1 :a_merge_0_2" shape="797.24,150.73 803.92,138.43 800.55,136.60 798.04,135.28 795.94,134.25 793.80,133.30 791.18,132.21 787.62,130.78 783.72,140.53 786.93,142.10 789.07,143.67 790.64,145.29 792.17,146.99 794.20,148.79" radius="9.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="a_off" type="priority" x="766.06" y="476.76" incLanes="ae1_a_off_0 ae1_a_off_1 ae1_a_off_2" intLanes=":a_off_0_0 :a_off_1_0 :a_off_1_1 :a_off_1_2" shape="784.50,470.74 781.24,460.73 778.55,461.74 776.64,462.00 775.50,461.50 775.13,460.26 775.54,458.26 776.73,455.51 773.60,453.94 771.45,457.60 768.92,460.76 766.02,463.41 762.75,465.57 759.10,467.22 755.07,468.37 757.26,478.64 763.16,477.33 767.49,476.25 771.03,475.23 774.53,474.09 778.77,472.65" radius="9.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="a_on" type="priority" x="877.18" y="208.50" incLanes="a_off_a_on_0 a_off_a_on_1 a_off_a_on_2 g20_a_on_0" intLanes=":a_on_0_0 :a_on_0_1 :a_on_0_2 :a_on_3_0" shape="872.70,222.86 882.06,218.10 879.88,213.83 878.22,210.69 876.79,208.15 875.26,205.66 873.33,202.68 870.68,198.68 859.01,206.41 860.32,208.85 860.96,211.17 860.92,213.38 860.21,215.46 858.81,217.42 856.74,219.27 858.82,222.08 861.93,220.09 864.72,218.94 867.19,218.65 869.34,219.20 871.18,220.61" radius="9.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="ae1" type="priority" x="589.30" y="429.40" incLanes="aw2_ae1_0 aw2_ae1_1 aw2_ae1_2" intLanes=":ae1_0_0 :ae1_0_1 :ae1_0_2" shape="589.50,429.58 596.53,421.78 589.11,429.21" radius="9.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="ae2" type="priority" x="589.30" y="170.60" incLanes="a_merge_ae2_0 a_merge_ae2_1 a_merge_ae2_2" intLanes=":ae2_0_0 :ae2_0_1 :ae2_0_2" shape="596.52,178.23 589.52,170.41 589.09,170.81" radius="9.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="aw1" type="priority" x="320.60" y="439.30" incLanes="ae2_aw1_0 ae2_aw1_1 ae2_aw1_2" intLanes=":aw1_0_0 :aw1_0_1 :aw1_0_2" shape="328.02,446.72 320.60,439.30 327.63,447.10" radius="9.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="aw2" type="priority" x="320.60" y="160.70" incLanes="aw1_aw2_0 aw1_aw2_1 aw1_aw2_2" intLanes=":aw2_0_0 :aw2_0_1 :aw2_0_2" shape="320.60,160.70 328.02,153.28 327.63,152.90" radius="9.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="b_merge" type="priority" x="605.71" y="461.37" incLanes="b_on_b_merge_0 b_on_b_merge_1 b_on_b_merge_2 b_on_b_merge_3" intLanes=":b_merge_0_0 :b_merge_0_1 :b_merge_0_2" shape="605.57,477.74 612.93,465.82 609.87,463.94 607.63,462.52 605.81,461.31 604.03,460.04 601.90,458.44 599.05,456.26 592.66,464.60 595.61,467.18 597.52,469.42 598.92,471.45 600.37,473.43 602.40,475.47" radius="9.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="b_off" type="priority" x="858.00" y="439.30" incLanes="be2_b_off_0 be2_b_off_1 be2_b_off_2" intLanes=":b_off_0_0 :b_off_1_0 :b_off_1_1 :b_off_1_2" shape="864.31,447.98 856.51,440.95 853.44,444.29 851.07,446.67 848.99,448.50 846.78,450.19 844.04,452.15 840.34,454.80 847.41,462.64 849.39,461.39 850.90,460.84 851.96,460.98 852.55,461.82 852.69,463.37 852.37,465.61 855.79,466.34 856.68,462.07 857.43,458.86 858.30,456.27 859.56,453.89 861.48,451.27" radius="9.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="b_on" type="priority" x="667.71" y="490.29" incLanes="o1_b_on_0 b_off_b_on_0 b_off_b_on_1 b_off_b_on_2" intLanes=":b_on_0_0 :b_on_1_0 :b_on_1_1 :b_on_1_2" shape="678.06,514.70 681.07,512.93 679.44,509.81 678.65,507.37 678.68,505.62 679.54,504.54 681.24,504.15 683.76,504.43 685.94,494.16 682.17,493.43 679.35,493.01 677.02,492.69 674.72,492.28 671.97,491.61 668.31,490.49 663.90,503.78 667.58,505.03 670.33,506.15 672.46,507.41 674.25,509.07 676.02,511.42" radius="9.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="be1" type="priority" x="579.40" y="439.30" incLanes="b_merge_be1_0 b_merge_be1_1 b_merge_be1_2" intLanes=":be1_0_0 :be1_0_1 :be1_0_2" shape="572.38,447.11 579.47,439.37 579.33,439.23 571.90,446.65" radius="9.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="be2" type="priority" x="579.40" y="160.70" incLanes="bw1_be2_0 bw1_be2_1 bw1_be2_2" intLanes=":be2_0_0 :be2_0_1 :be2_0_2" shape="579.40,160.70 572.37,152.90 571.98,153.28" radius="9.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bw1" type="priority" x="310.70" y="429.40" incLanes="bw2_bw1_0 bw2_bw1_1 bw2_bw1_2" intLanes=":bw1_0_0 :bw1_0_1 :bw1_0_2" shape="310.89,429.21 303.47,421.78 310.50,429.58" radius="9.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bw2" type="priority" x="310.70" y="170.60" incLanes="be1_bw2_0 be1_bw2_1 be1_bw2_2" intLanes=":bw2_0_0 :bw2_0_1 :bw2_0_2" shape="303.47,178.22 310.89,170.79 310.50,170.42" radius="9.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="g00.g01" type="priority" x="650.00" y="244.00" incLanes="g01_g00_0 g01_g00_1 g00.g10.g01_0 g00.g10.g01_1 :g00.g01_w1_0" intLanes=":g00.g01_0_0 :g00.g01_1_0 :g00.g01_c0_0" shape="644.50,244.27 655.50,244.27 644.55,243.19 644.52,243.59 644.51,243.73 644.50,243.87" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="g00.g10" type="priority" x="664.00" y="230.00" incLanes="g10_g00_0 g10_g00_1 g00.g01.g10_0 g00.g01.g10_1 :g00.g10_w1_0" intLanes=":g00.g10_0_0 :g00.g10_1_0 :g00.g10_c0_0" shape="664.27,235.50 664.27,224.50 663.87,224.50 663.73,224.51 663.59,224.52 663.19,224.55" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="g01" type="priority" x="650.00" y="300.00" incLanes="g02_g01_0 g02_g01_1 g11_g01_0 g11_g01_1 g00_g01_0 g00_g01_1 :g01_w1_0 :g01_w2_0 :g01_w0_0" intLanes=":g01_0_0 :g01_6_0 :g01_2_0 :g01_3_0 :g01_7_0 :g01_5_0 :g01_c0_0 :g01_c1_0 :g01_c2_0" shape="644.50,314.50 655.50,314.50 655.75,311.75 656.50,309.50 657.75,307.75 659.50,306.50 661.75,305.75 664.50,305.50 664.50,294.50 661.75,294.25 659.50,293.50 657.75,292.25 656.50,290.50 655.75,288.25 655.50,285.50 644.50,285.50" radius="9.00">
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
    <junction id="g02.g01" type="priority" x="650.00" y="356.00" incLanes="g02.g12.g01_0 g02.g12.g01_1 g01_g02_0 g01_g02_1 :g02.g01_w1_0" intLanes=":g02.g01_0_0 :g02.g01_1_0 :g02.g01_c0_0" shape="644.55,356.81 655.50,355.73 644.50,355.73 644.50,356.13 644.51,356.27 644.52,356.41" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="g02.g12" type="priority" x="664.00" y="370.00" incLanes="g12_g02_0 g12_g02_1 g02.g01.g12_0 g02.g01.g12_1 :g02.g12_w1_0" intLanes=":g02.g12_0_0 :g02.g12_1_0 :g02.g12_c0_0" shape="664.27,375.50 664.27,364.50 663.19,375.45 663.59,375.48 663.73,375.49 663.87,375.50" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="g10" type="priority" x="720.00" y="230.00" incLanes="g11_g10_0 g11_g10_1 g20_g10_0 g20_g10_1 g00_g10_0 g00_g10_1 :g10_w1_0 :g10_w2_0 :g10_w0_0" intLanes=":g10_0_0 :g10_1_0 :g10_6_0 :g10_3_0 :g10_4_0 :g10_7_0 :g10_c0_0 :g10_c1_0 :g10_c2_0" shape="714.50,244.50 725.50,244.50 725.75,241.75 726.50,239.50 727.75,237.75 729.50,236.50 731.75,235.75 734.50,235.50 734.50,224.50 705.50,224.50 705.50,235.50 708.25,235.75 710.50,236.50 712.25,237.75 713.50,239.50 714.25,241.75" radius="9.00">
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
    <junction id="g11" type="traffic_light" x="720.00" y="300.00" incLanes="g12_g11_0 g12_g11_1 g21_g11_0 g21_g11_1 g10_g11_0 g10_g11_1 g01_g11_0 g01_g11_1 :g11_w1_0 :g11_w2_0 :g11_w3_0 :g11_w0_0" intLanes=":g11_12_0 :g11_1_0 :g11_13_0 :g11_14_0 :g11_4_0 :g11_15_0 :g11_16_0 :g11_7_0 :g11_17_0 :g11_18_0 :g11_10_0 :g11_19_0 :g11_c0_0 :g11_c1_0 :g11_c2_0 :g11_c3_0" shape="714.50,314.50 725.50,314.50 725.75,311.75 726.50,309.50 727.75,307.75 729.50,306.50 731.75,305.75 734.50,305.50 734.50,294.50 731.75,294.25 729.50,293.50 727.75,292.25 726.50,290.50 725.75,288.25 725.50,285.50 714.50,285.50 714.25,288.25 713.50,290.50 712.25,292.25 710.50,293.50 708.25,294.25 705.50,294.50 705.50,305.50 708.25,305.75 710.50,306.50 712.25,307.75 713.50,309.50 714.25,311.75" radius="9.00">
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
    <junction id="g12" type="priority" x="720.00" y="370.00" incLanes="g22_g12_0 g22_g12_1 g11_g12_0 g11_g12_1 g02_g12_0 g02_g12_1 :g12_w1_0 :g12_w2_0 :g12_w0_0" intLanes=":g12_0_0 :g12_6_0 :g12_2_0 :g12_3_0 :g12_7_0 :g12_5_0 :g12_c0_0 :g12_c1_0 :g12_c2_0" shape="734.50,375.50 734.50,364.50 731.75,364.25 729.50,363.50 727.75,362.25 726.50,360.50 725.75,358.25 725.50,355.50 714.50,355.50 714.25,358.25 713.50,360.50 712.25,362.25 710.50,363.50 708.25,364.25 705.50,364.50 705.50,375.50" radius="9.00">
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
    <junction id="g20" type="priority" x="790.00" y="230.00" incLanes="g21_g20_0 g21_g20_1 g10_g20_0 g10_g20_1 :g20_w1_0 :g20_w2_0 :g20_w0_0" intLanes=":g20_4_0 :g20_5_0 :g20_2_0 :g20_3_0 :g20_c0_0 :g20_c1_0 :g20_c2_0" shape="784.50,244.50 795.50,244.50 795.75,240.30 796.49,236.93 797.73,234.39 799.47,232.67 801.71,231.79 804.44,231.73 804.85,228.26 798.61,227.37 794.00,226.50 790.22,225.72 786.42,225.08 781.79,224.66 775.50,224.50 775.50,235.50 778.25,235.75 780.50,236.50 782.25,237.75 783.50,239.50 784.25,241.75" radius="9.00">
        <request index="0" response="1000000" foes="1010000" cont="1"/>
        <request index="1" response="0101100" foes="0111100" cont="1"/>
        <request index="2" response="0000000" foes="1100010" cont="0"/>
        <request index="3" response="0010000" foes="1010010" cont="0"/>
        <request index="4" response="0000011" foes="0001011" cont="0"/>
        <request index="5" response="0000100" foes="0000110" cont="0"/>
        <request index="6" response="0001100" foes="0001101" cont="0"/>
    </junction>
    <junction id="g21" type="priority" x="790.00" y="300.00" incLanes="g22_g21_0 g22_g21_1 g20_g21_0 g20_g21_1 g11_g21_0 g11_g21_1 :g21_w1_0 :g21_w2_0 :g21_w0_0" intLanes=":g21_6_0 :g21_1_0 :g21_2_0 :g21_7_0 :g21_4_0 :g21_5_0 :g21_c0_0 :g21_c1_0 :g21_c2_0" shape="784.50,314.50 795.50,314.50 795.50,285.50 784.50,285.50 784.25,288.25 783.50,290.50 782.25,292.25 780.50,293.50 778.25,294.25 775.50,294.50 775.50,305.50 778.25,305.75 780.50,306.50 782.25,307.75 783.50,309.50 784.25,311.75" radius="9.00">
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
    <junction id="g22" type="priority" x="790.00" y="370.00" incLanes="o1_g22_0 g21_g22_0 g21_g22_1 g12_g22_0 g12_g22_1 a_off_g22_0 :g22_w0_0 :g22_w1_0 :g22_w2_0 :g22_w3_0" intLanes=":g22_0_0 :g22_1_0 :g22_2_0 :g22_3_0 :g22_4_0 :g22_5_0 :g22_9_0 :g22_7_0 :g22_8_0 :g22_c0_0 :g22_c1_0 :g22_c2_0 :g22_c3_0" shape="786.50,411.81 793.50,411.81 795.50,355.50 784.50,355.50 784.25,358.25 783.50,360.50 782.25,362.25 780.50,363.50 778.25,364.25 775.50,364.50 775.50,375.50 779.14,376.76 781.53,380.33 782.84,385.89 783.24,393.13 782.93,401.73 782.07,411.39 785.55,411.76" radius="9.00">
        <request index="0"  response="0100111000000" foes="0101111001000" cont="0"/>
        <request index="1"  response="0000110110000" foes="0011110111000" cont="0"/>
        <request index="2"  response="0000100000000" foes="0011100100000" cont="0"/>
        <request index="3"  response="0100011000011" foes="0110011100011" cont="0"/>
        <request index="4"  response="0010010000000" foes="0110010000010" cont="0"/>
        <request index="5"  response="0001110001100" foes="0101110001110" cont="0"/>
        <request index="6"  response="0100000000000" foes="1100000001001" cont="1"/>
        <request index="7"  response="0000000000000" foes="1010000111011" cont="0"/>
        <request index="8"  response="0001000000000" foes="1001000100111" cont="0"/>
        <request index="9"  response="0000000000111" foes="0000100100111" cont="0"/>
        <request index="10" response="0000010001110" foes="0000010011110" cont="0"/>
        <request index="11" response="0000000110000" foes="0000001111001" cont="0"/>
        <request index="12" response="0000111000000" foes="0000111000000" cont="0"/>
    </junction>
    <junction id="o1" type="priority" x="790.00" y="590.00" incLanes="b_off_o1_0 g22_o1_0" intLanes=":o1_0_0 :o1_1_0 :o1_2_0" shape="802.34,582.61 799.86,580.14 797.92,581.83 796.33,582.67 795.09,582.66 794.21,581.79 793.68,580.07 793.50,577.50 786.50,577.50 786.26,580.99 785.53,583.72 784.32,585.67 782.62,586.86 780.44,587.29 777.77,586.94 776.92,590.34 781.56,591.11 786.03,591.05 790.35,590.18 794.51,588.48 798.50,585.95" radius="9.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>

    <junction id=":g01_6_0" type="internal" x="649.11" y="308.49" incLanes=":g01_1_0 g00_g01_1" intLanes=":g01_3_0 :g01_4_0 :g01_5_0 :g01_c0_0 :g01_c1_0"/>
    <junction id=":g01_7_0" type="internal" x="660.50" y="297.68" incLanes=":g01_4_0" intLanes=":g01_1_0 :g01_c1_0 :g01_c2_0"/>
    <junction id=":g10_6_0" type="internal" x="722.32" y="240.50" incLanes=":g10_2_0" intLanes=":g10_5_0 :g10_c0_0 :g10_c1_0"/>
    <junction id=":g10_7_0" type="internal" x="711.51" y="229.11" incLanes=":g10_5_0 g20_g10_1" intLanes=":g10_1_0 :g10_2_0 :g10_3_0 :g10_c0_0 :g10_c2_0"/>
    <junction id=":g11_12_0" type="internal" x="709.50" y="302.32" incLanes=":g11_0_0" intLanes=":g11_4_0 :g11_8_0 :g11_c0_0 :g11_c3_0"/>
    <junction id=":g11_13_0" type="internal" x="719.11" y="308.49" incLanes=":g11_2_0 g10_g11_1" intLanes=":g11_4_0 :g11_5_0 :g11_6_0 :g11_7_0 :g11_10_0 :g11_11_0 :g11_c0_0 :g11_c1_0"/>
    <junction id=":g11_14_0" type="internal" x="722.32" y="310.50" incLanes=":g11_3_0" intLanes=":g11_7_0 :g11_11_0 :g11_c0_0 :g11_c1_0"/>
    <junction id=":g11_15_0" type="internal" x="728.49" y="300.89" incLanes=":g11_5_0 g01_g11_1" intLanes=":g11_1_0 :g11_2_0 :g11_7_0 :g11_8_0 :g11_9_0 :g11_10_0 :g11_c1_0 :g11_c2_0"/>
    <junction id=":g11_16_0" type="internal" x="730.50" y="297.68" incLanes=":g11_6_0" intLanes=":g11_2_0 :g11_10_0 :g11_c1_0 :g11_c2_0"/>
    <junction id=":g11_17_0" type="internal" x="720.89" y="291.51" incLanes=":g11_8_0 g12_g11_1" intLanes=":g11_0_0 :g11_1_0 :g11_4_0 :g11_5_0 :g11_10_0 :g11_11_0 :g11_c2_0 :g11_c3_0"/>
    <junction id=":g11_18_0" type="internal" x="717.68" y="289.50" incLanes=":g11_9_0" intLanes=":g11_1_0 :g11_5_0 :g11_c2_0 :g11_c3_0"/>
    <junction id=":g11_19_0" type="internal" x="711.51" y="299.11" incLanes=":g11_11_0 g21_g11_1" intLanes=":g11_1_0 :g11_2_0 :g11_3_0 :g11_4_0 :g11_7_0 :g11_8_0 :g11_c0_0 :g11_c3_0"/>
    <junction id=":g12_6_0" type="internal" x="728.49" y="370.89" incLanes=":g12_1_0 g02_g12_1" intLanes=":g12_3_0 :g12_4_0 :g12_5_0 :g12_c0_0 :g12_c1_0"/>
    <junction id=":g12_7_0" type="internal" x="717.68" y="359.50" incLanes=":g12_4_0" intLanes=":g12_1_0 :g12_c1_0 :g12_c2_0"/>
    <junction id=":g20_4_0" type="internal" x="779.50" y="232.32" incLanes=":g20_0_0" intLanes=":g20_c0_0 :g20_c2_0"/>
    <junction id=":g20_5_0" type="internal" x="788.68" y="241.51" incLanes=":g20_1_0 g10_g20_1" intLanes=":g20_2_0 :g20_3_0 :g20_c0_0 :g20_c1_0"/>
    <junction id=":g21_6_0" type="internal" x="779.50" y="302.32" incLanes=":g21_0_0" intLanes=":g21_3_0 :g21_c0_0 :g21_c2_0"/>
    <junction id=":g21_7_0" type="internal" x="790.89" y="291.51" incLanes=":g21_3_0 g22_g21_1" intLanes=":g21_0_0 :g21_1_0 :g21_5_0 :g21_c1_0 :g21_c2_0"/>
    <junction id=":g22_9_0" type="internal" x="779.50" y="373.65" incLanes=":g22_6_0" intLanes=":g22_0_0 :g22_3_0 :g22_c2_0 :g22_c3_0"/>

    <connection from="a_merge_ae2" to="ae2_aw1" fromLane="0" toLane="0" via=":ae2_0_0" dir="s" state="M"/>
    <connection from="a_merge_ae2" to="ae2_aw1" fromLane="1" toLane="1" via=":ae2_0_1" dir="s" state="M"/>
    <connection from="a_merge_ae2" to="ae2_aw1" fromLane="2" toLane="2" via=":ae2_0_2" dir="s" state="M"/>
    <connection from="a_off_a_on" to="a_on_a_merge" fromLane="0" toLane="1" via=":a_on_0_0" dir="s" state="M"/>
    <connection from="a_off_a_on" to="a_on_a_merge" fromLane="1" toLane="2" via=":a_on_0_1" dir="s" state="M"/>
    <connection from="a_off_a_on" to="a_on_a_merge" fromLane="2" toLane="3" via=":a_on_0_2" dir="s" state="M"/>
    <connection from="a_off_g22" to="g22_g12" fromLane="0" toLane="1" via=":g22_6_0" dir="r" state="m"/>
    <connection from="a_off_g22" to="g22_g21" fromLane="0" toLane="1" via=":g22_7_0" dir="s" state="M"/>
    <connection from="a_off_g22" to="g22_o1" fromLane="0" toLane="0" via=":g22_8_0" dir="l" state="m"/>
    <connection from="a_on_a_merge" to="a_merge_ae2" fromLane="1" toLane="0" via=":a_merge_0_0" dir="s" state="M"/>
    <connection from="a_on_a_merge" to="a_merge_ae2" fromLane="2" toLane="1" via=":a_merge_0_1" dir="s" state="M"/>
    <connection from="a_on_a_merge" to="a_merge_ae2" fromLane="3" toLane="2" via=":a_merge_0_2" dir="s" state="M"/>
    <connection from="ae1_a_off" to="a_off_g22" fromLane="0" toLane="0" via=":a_off_0_0" dir="r" state="M"/>
    <connection from="ae1_a_off" to="a_off_a_on" fromLane="0" toLane="0" via=":a_off_1_0" dir="s" state="M"/>
    <connection from="ae1_a_off" to="a_off_a_on" fromLane="1" toLane="1" via=":a_off_1_1" dir="s" state="M"/>
    <connection from="ae1_a_off" to="a_off_a_on" fromLane="2" toLane="2" via=":a_off_1_2" dir="s" state="M"/>
    <connection from="ae2_aw1" to="aw1_aw2" fromLane="0" toLane="0" via=":aw1_0_0" dir="s" state="M"/>
    <connection from="ae2_aw1" to="aw1_aw2" fromLane="1" toLane="1" via=":aw1_0_1" dir="s" state="M"/>
    <connection from="ae2_aw1" to="aw1_aw2" fromLane="2" toLane="2" via=":aw1_0_2" dir="s" state="M"/>
    <connection from="aw1_aw2" to="aw2_ae1" fromLane="0" toLane="0" via=":aw2_0_0" dir="s" state="M"/>
    <connection from="aw1_aw2" to="aw2_ae1" fromLane="1" toLane="1" via=":aw2_0_1" dir="s" state="M"/>
    <connection from="aw1_aw2" to="aw2_ae1" fromLane="2" toLane="2" via=":aw2_0_2" dir="s" state="M"/>
    <connection from="aw2_ae1" to="ae1_a_off" fromLane="0" toLane="0" via=":ae1_0_0" dir="s" state="M"/>
    <connection from="aw2_ae1" to="ae1_a_off" fromLane="1" toLane="1" via=":ae1_0_1" dir="s" state="M"/>
    <connection from="aw2_ae1" to="ae1_a_off" fromLane="2" toLane="2" via=":ae1_0_2" dir="s" state="M"/>
    <connection from="b_merge_be1" to="be1_bw2" fromLane="0" toLane="0" via=":be1_0_0" dir="s" state="M"/>
    <connection from="b_merge_be1" to="be1_bw2" fromLane="1" toLane="1" via=":be1_0_1" dir="s" state="M"/>
    <connection from="b_merge_be1" to="be1_bw2" fromLane="2" toLane="2" via=":be1_0_2" dir="s" state="M"/>
    <connection from="b_off_b_on" to="b_on_b_merge" fromLane="0" toLane="1" via=":b_on_1_0" dir="s" state="M"/>
    <connection from="b_off_b_on" to="b_on_b_merge" fromLane="1" toLane="2" via=":b_on_1_1" dir="s" state="M"/>
    <connection from="b_off_b_on" to="b_on_b_merge" fromLane="2" toLane="3" via=":b_on_1_2" dir="s" state="M"/>
    <connection from="b_off_o1" to="o1_b_on" fromLane="0" toLane="0" via=":o1_0_0" dir="L" state="M"/>
    <connection from="b_off_o1" to="o1_g22" fromLane="0" toLane="0" via=":o1_1_0" dir="l" state="M"/>
    <connection from="b_on_b_merge" to="b_merge_be1" fromLane="1" toLane="0" via=":b_merge_0_0" dir="s" state="M"/>
    <connection from="b_on_b_merge" to="b_merge_be1" fromLane="2" toLane="1" via=":b_merge_0_1" dir="s" state="M"/>
    <connection from="b_on_b_merge" to="b_merge_be1" fromLane="3" toLane="2" via=":b_merge_0_2" dir="s" state="M"/>
    <connection from="be1_bw2" to="bw2_bw1" fromLane="0" toLane="0" via=":bw2_0_0" dir="s" state="M"/>
    <connection from="be1_bw2" to="bw2_bw1" fromLane="1" toLane="1" via=":bw2_0_1" dir="s" state="M"/>
    <connection from="be1_bw2" to="bw2_bw1" fromLane="2" toLane="2" via=":bw2_0_2" dir="s" state="M"/>
    <connection from="be2_b_off" to="b_off_o1" fromLane="0" toLane="0" via=":b_off_0_0" dir="R" state="M"/>
    <connection from="be2_b_off" to="b_off_b_on" fromLane="0" toLane="0" via=":b_off_1_0" dir="s" state="M"/>
    <connection from="be2_b_off" to="b_off_b_on" fromLane="1" toLane="1" via=":b_off_1_1" dir="s" state="M"/>
    <connection from="be2_b_off" to="b_off_b_on" fromLane="2" toLane="2" via=":b_off_1_2" dir="s" state="M"/>
    <connection from="bw1_be2" to="be2_b_off" fromLane="0" toLane="0" via=":be2_0_0" dir="s" state="M"/>
    <connection from="bw1_be2" to="be2_b_off" fromLane="1" toLane="1" via=":be2_0_1" dir="s" state="M"/>
    <connection from="bw1_be2" to="be2_b_off" fromLane="2" toLane="2" via=":be2_0_2" dir="s" state="M"/>
    <connection from="bw2_bw1" to="bw1_be2" fromLane="0" toLane="0" via=":bw1_0_0" dir="s" state="M"/>
    <connection from="bw2_bw1" to="bw1_be2" fromLane="1" toLane="1" via=":bw1_0_1" dir="s" state="M"/>
    <connection from="bw2_bw1" to="bw1_be2" fromLane="2" toLane="2" via=":bw1_0_2" dir="s" state="M"/>
    <connection from="g00.g01.g10" to="g00_g10" fromLane="1" toLane="1" via=":g00.g10_1_0" dir="s" state="M"/>
    <connection from="g00.g10.g01" to="g00_g01" fromLane="1" toLane="1" via=":g00.g01_1_0" dir="s" state="M"/>
    <connection from="g00_g01" to="g01_g11" fromLane="1" toLane="1" via=":g01_4_0" dir="r" state="m"/>
    <connection from="g00_g01" to="g01_g02" fromLane="1" toLane="1" via=":g01_5_0" dir="s" state="M"/>
    <connection from="g00_g10" to="g10_g20" fromLane="1" toLane="1" via=":g10_4_0" dir="s" state="M"/>
    <connection from="g00_g10" to="g10_g11" fromLane="1" toLane="1" via=":g10_5_0" dir="l" state="m"/>
    <connection from="g01_g00" to="g00.g01.g10" fromLane="1" toLane="1" via=":g00.g01_0_0" dir="s" state="M"/>
    <connection from="g01_g02" to="g02.g01.g12" fromLane="1" toLane="1" via=":g02.g01_1_0" dir="s" state="M"/>
    <connection from="g01_g11" to="g11_g10" fromLane="1" toLane="1" via=":g11_9_0" tl="g11" linkIndex="9" dir="r" state="o"/>
    <connection from="g01_g11" to="g11_g21" fromLane="1" toLane="1" via=":g11_10_0" tl="g11" linkIndex="10" dir="s" state="o"/>
    <connection from="g01_g11" to="g11_g12" fromLane="1" toLane="1" via=":g11_11_0" tl="g11" linkIndex="11" dir="l" state="o"/>
    <connection from="g02.g01.g12" to="g02_g12" fromLane="1" toLane="1" via=":g02.g12_1_0" dir="s" state="M"/>
    <connection from="g02.g12.g01" to="g02_g01" fromLane="1" toLane="1" via=":g02.g01_0_0" dir="s" state="M"/>
    <connection from="g02_g01" to="g01_g00" fromLane="1" toLane="1" via=":g01_0_0" dir="s" state="M"/>
    <connection from="g02_g01" to="g01_g11" fromLane="1" toLane="1" via=":g01_1_0" dir="l" state="m"/>
    <connection from="g02_g12" to="g12_g11" fromLane="1" toLane="1" via=":g12_4_0" dir="r" state="m"/>
    <connection from="g02_g12" to="g12_g22" fromLane="1" toLane="1" via=":g12_5_0" dir="s" state="M"/>
    <connection from="g10_g00" to="g00.g10.g01" fromLane="1" toLane="1" via=":g00.g10_0_0" dir="s" state="M"/>
    <connection from="g10_g11" to="g11_g21" fromLane="1" toLane="1" via=":g11_6_0" tl="g11" linkIndex="6" dir="r" state="o"/>
    <connection from="g10_g11" to="g11_g12" fromLane="1" toLane="1" via=":g11_7_0" tl="g11" linkIndex="7" dir="s" state="o"/>
    <connection from="g10_g11" to="g11_g01" fromLane="1" toLane="1" via=":g11_8_0" tl="g11" linkIndex="8" dir="l" state="o"/>
    <connection from="g10_g20" to="g20_a_on" fromLane="1" toLane="0" via=":g20_2_0" dir="s" state="M"/>
    <connection from="g10_g20" to="g20_g21" fromLane="1" toLane="1" via=":g20_3_0" dir="l" state="m"/>
    <connection from="g11_g01" to="g01_g02" fromLane="1" toLane="1" via=":g01_2_0" dir="r" state="m"/>
    <connection from="g11_g01" to="g01_g00" fromLane="1" toLane="1" via=":g01_3_0" dir="l" state="m"/>
    <connection from="g11_g10" to="g10_g00" fromLane="1" toLane="1" via=":g10_0_0" dir="r" state="m"/>
    <connection from="g11_g10" to="g10_g20" fromLane="1" toLane="1" via=":g10_1_0" dir="l" state="m"/>
    <connection from="g11_g12" to="g12_g22" fromLane="1" toLane="1" via=":g12_2_0" dir="r" state="m"/>
    <connection from="g11_g12" to="g12_g02" fromLane="1" toLane="1" via=":g12_3_0" dir="l" state="m"/>
    <connection from="g11_g21" to="g21_g20" fromLane="1" toLane="1" via=":g21_4_0" dir="r" state="m"/>
    <connection from="g11_g21" to="g21_g22" fromLane="1" toLane="1" via=":g21_5_0" dir="l" state="m"/>
    <connection from="g12_g02" to="g02.g12.g01" fromLane="1" toLane="1" via=":g02.g12_0_0" dir="s" state="M"/>
    <connection from="g12_g11" to="g11_g01" fromLane="1" toLane="1" via=":g11_0_0" tl="g11" linkIndex="0" dir="r" state="o"/>
    <connection from="g12_g11" to="g11_g10" fromLane="1" toLane="1" via=":g11_1_0" tl="g11" linkIndex="1" dir="s" state="o"/>
    <connection from="g12_g11" to="g11_g21" fromLane="1" toLane="1" via=":g11_2_0" tl="g11" linkIndex="2" dir="l" state="o"/>
    <connection from="g12_g22" to="g22_g21" fromLane="1" toLane="1" via=":g22_4_0" dir="r" state="m"/>
    <connection from="g12_g22" to="g22_o1" fromLane="1" toLane="0" via=":g22_5_0" dir="l" state="m"/>
    <connection from="g20_a_on" to="a_on_a_merge" fromLane="0" toLane="0" via=":a_on_3_0" dir="r" state="M"/>
    <connection from="g20_g10" to="g10_g11" fromLane="1" toLane="1" via=":g10_2_0" dir="r" state="m"/>
    <connection from="g20_g10" to="g10_g00" fromLane="1" toLane="1" via=":g10_3_0" dir="s" state="M"/>
    <connection from="g20_g21" to="g21_g22" fromLane="1" toLane="1" via=":g21_2_0" dir="s" state="M"/>
    <connection from="g20_g21" to="g21_g11" fromLane="1" toLane="1" via=":g21_3_0" dir="l" state="m"/>
    <connection from="g21_g11" to="g11_g12" fromLane="1" toLane="1" via=":g11_3_0" tl="g11" linkIndex="3" dir="r" state="o"/>
    <connection from="g21_g11" to="g11_g01" fromLane="1" toLane="1" via=":g11_4_0" tl="g11" linkIndex="4" dir="s" state="o"/>
    <connection from="g21_g11" to="g11_g10" fromLane="1" toLane="1" via=":g11_5_0" tl="g11" linkIndex="5" dir="l" state="o"/>
    <connection from="g21_g20" to="g20_g10" fromLane="1" toLane="1" via=":g20_0_0" dir="r" state="m"/>
    <connection from="g21_g20" to="g20_a_on" fromLane="1" toLane="0" via=":g20_1_0" dir="l" state="m"/>
    <connection from="g21_g22" to="g22_o1" fromLane="1" toLane="0" via=":g22_2_0" dir="s" state="m"/>
    <connection from="g21_g22" to="g22_g12" fromLane="1" toLane="1" via=":g22_3_0" dir="l" state="m"/>
    <connection from="g22_g12" to="g12_g02" fromLane="1" toLane="1" via=":g12_0_0" dir="s" state="M"/>
    <connection from="g22_g12" to="g12_g11" fromLane="1" toLane="1" via=":g12_1_0" dir="l" state="m"/>
    <connection from="g22_g21" to="g21_g11" fromLane="1" toLane="1" via=":g21_0_0" dir="r" state="m"/>
    <connection from="g22_g21" to="g21_g20" fromLane="1" toLane="1" via=":g21_1_0" dir="s" state="M"/>
    <connection from="g22_o1" to="o1_b_on" fromLane="0" toLane="0" via=":o1_2_0" dir="l" state="m"/>
    <connection from="o1_b_on" to="b_on_b_merge" fromLane="0" toLane="0" via=":b_on_0_0" dir="s" state="M"/>
    <connection from="o1_g22" to="g22_g12" fromLane="0" toLane="1" via=":g22_0_0" dir="r" state="m"/>
    <connection from="o1_g22" to="g22_g21" fromLane="0" toLane="1" via=":g22_1_0" dir="s" state="m"/>

    <connection from=":a_merge_0" to="a_merge_ae2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a_merge_0" to="a_merge_ae2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a_merge_0" to="a_merge_ae2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":a_off_0" to="a_off_g22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a_off_1" to="a_off_a_on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a_off_1" to="a_off_a_on" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a_off_1" to="a_off_a_on" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":a_on_0" to="a_on_a_merge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a_on_0" to="a_on_a_merge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":a_on_0" to="a_on_a_merge" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":a_on_3" to="a_on_a_merge" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ae1_0" to="ae1_a_off" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ae1_0" to="ae1_a_off" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ae1_0" to="ae1_a_off" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":ae2_0" to="ae2_aw1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ae2_0" to="ae2_aw1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ae2_0" to="ae2_aw1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":aw1_0" to="aw1_aw2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":aw1_0" to="aw1_aw2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":aw1_0" to="aw1_aw2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":aw2_0" to="aw2_ae1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":aw2_0" to="aw2_ae1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":aw2_0" to="aw2_ae1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":b_merge_0" to="b_merge_be1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b_merge_0" to="b_merge_be1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":b_merge_0" to="b_merge_be1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":b_off_0" to="b_off_o1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":b_off_1" to="b_off_b_on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b_off_1" to="b_off_b_on" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":b_off_1" to="b_off_b_on" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":b_on_0" to="b_on_b_merge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b_on_1" to="b_on_b_merge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b_on_1" to="b_on_b_merge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":b_on_1" to="b_on_b_merge" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":be1_0" to="be1_bw2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":be1_0" to="be1_bw2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":be1_0" to="be1_bw2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":be2_0" to="be2_b_off" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":be2_0" to="be2_b_off" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":be2_0" to="be2_b_off" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bw1_0" to="bw1_be2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bw1_0" to="bw1_be2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bw1_0" to="bw1_be2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bw2_0" to="bw2_bw1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bw2_0" to="bw2_bw1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bw2_0" to="bw2_bw1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":g00.g01_0" to="g00.g01.g10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g00.g01_1" to="g00_g01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g00.g10_0" to="g00.g10.g01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g00.g10_1" to="g00_g10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g01_0" to="g01_g00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g01_1" to="g01_g11" fromLane="0" toLane="1" via=":g01_6_0" dir="l" state="m"/>
    <connection from=":g01_6" to="g01_g11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":g01_2" to="g01_g02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":g01_3" to="g01_g00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g01_4" to="g01_g11" fromLane="0" toLane="1" via=":g01_7_0" dir="r" state="m"/>
    <connection from=":g01_7" to="g01_g11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g01_5" to="g01_g02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g02.g01_0" to="g02_g01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g02.g01_1" to="g02.g01.g12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g02.g12_0" to="g02.g12.g01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g02.g12_1" to="g02_g12" fromLane="0" toLane="1" dir="s" state="M"/>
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
    <connection from=":g20_0" to="g20_g10" fromLane="0" toLane="1" via=":g20_4_0" dir="r" state="m"/>
    <connection from=":g20_4" to="g20_g10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g20_1" to="g20_a_on" fromLane="0" toLane="0" via=":g20_5_0" dir="l" state="m"/>
    <connection from=":g20_5" to="g20_a_on" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":g20_2" to="g20_a_on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_3" to="g20_g21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g21_0" to="g21_g11" fromLane="0" toLane="1" via=":g21_6_0" dir="r" state="m"/>
    <connection from=":g21_6" to="g21_g11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g21_1" to="g21_g20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g21_2" to="g21_g22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g21_3" to="g21_g11" fromLane="0" toLane="1" via=":g21_7_0" dir="l" state="m"/>
    <connection from=":g21_7" to="g21_g11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":g21_4" to="g21_g20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":g21_5" to="g21_g22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g22_0" to="g22_g12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":g22_1" to="g22_g21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g22_2" to="g22_o1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_3" to="g22_g12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":g22_4" to="g22_g21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":g22_5" to="g22_o1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":g22_6" to="g22_g12" fromLane="0" toLane="1" via=":g22_9_0" dir="r" state="m"/>
    <connection from=":g22_9" to="g22_g12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":g22_7" to="g22_g21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":g22_8" to="g22_o1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":o1_0" to="o1_b_on" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":o1_1" to="o1_g22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":o1_2" to="o1_b_on" fromLane="0" toLane="0" dir="l" state="M"/>

    <connection from=":g00.g01_c0" to=":g00.g01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g00.g01_w0" to="g00.g01.g10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g01_g00" to=":g00.g01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g00.g01_w1" to=":g00.g01_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g00.g01_w1" to="g00_g01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g00.g10.g01" to=":g00.g01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g00.g10_c0" to=":g00.g10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g00.g10_w0" to="g00.g10.g01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g10_g00" to=":g00.g10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g00.g10_w1" to=":g00.g10_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g00.g10_w1" to="g00_g10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g00.g01.g10" to=":g00.g10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_c0" to=":g01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_c1" to=":g01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_c2" to=":g01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_w0" to=":g01_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g01_w0" to="g01_g00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g02_g01" to=":g01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_w1" to=":g01_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g01_w1" to="g01_g02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g11_g01" to=":g01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g01_w2" to=":g01_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g01_w2" to="g01_g11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g00_g01" to=":g01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02.g01_c0" to=":g02.g01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02.g01_w0" to="g02_g01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g02.g12.g01" to=":g02.g01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02.g01_w1" to=":g02.g01_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g02.g01_w1" to="g02.g01.g12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g01_g02" to=":g02.g01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02.g12_c0" to=":g02.g12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02.g12_w0" to="g02.g12.g01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g12_g02" to=":g02.g12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g02.g12_w1" to=":g02.g12_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g02.g12_w1" to="g02_g12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g02.g01.g12" to=":g02.g12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":g20_c1" to=":g20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_c2" to=":g20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_w0" to=":g20_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g20_w0" to="g20_g10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g21_g20" to=":g20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_w1" to=":g20_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g20_w1" to="g20_g21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g20_w2" to=":g20_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="g10_g20" to=":g20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":g22_c0" to=":g22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_c1" to=":g22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_c2" to=":g22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_c3" to=":g22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_w0" to=":g22_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="g21_g22" to=":g22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_w1" to=":g22_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g22_w1" to="g22_g21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="g12_g22" to=":g22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_w2" to=":g22_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":g22_w2" to="g22_g12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":g22_w3" to=":g22_c3" fromLane="0" toLane="0" dir="s" state="m"/>
</net>
