# blessed by `triax bless`: the reference `triax check` compares with

runs:
  consolidate[f=0.0]:
    output: "376c646aea774e64"
    quantities:
      /consolidation/void_ratio: [0.9955655986769679, 0.9910066640714366, 0.9823700834471861, 0.9654914007753677]
  consolidate[f=0.1]:
    output: "973052c8d6dfebf0"
    quantities:
      /consolidation/void_ratio: [0.7743961196778778, 0.7697170614287973, 0.7608488570158258, 0.7451221946533838]
  fit:
    output: "c35301ef30e4b29f"
    quantities:
      /peaks/peak_stress_ratio: [1.0155396479063161, 0.7916950505006123, 0.9195594983792794, 0.8651451000951855, 1.2511501093448343, 0.9675062919784099, 1.0636857485094597, 0.8736216608296133]
  micro[f=0.0]:
    output: "95b92dd87023f189"
    quantities:
      /summary/skeleton_void_ratio: [1.1381059985824657, 1.0247525397336643, 1.015969576386969, 0.9988048143478316, 1.5706566799440687, 1.5762764138302454, 1.3230883916749503, 1.4549353816744481, 1.5060660443240133, 1.2980451038442855, 1.1755284370614443, 1.1755252782554066, 1.3316234468665318, 1.1015880560376827, 1.0344747757757173, 1.0797581273990138]
  micro[f=0.1]:
    output: "2e2d80424586d4e2"
    quantities:
      /summary/skeleton_void_ratio: [1.2262123618540048, 1.262925592183591, 1.1290853139378023, 1.0362144940076492, 1.3827690237483834, 1.4659209526045867, 1.3947227759906353, 1.2767576066272077, 1.2782766909604413, 1.3963799753315285, 1.269409281728882, 1.189831310326068, 1.2114089683584734, 1.151223036325671, 1.0038027393633893, 1.0457065079408856]
  pack[f=0.0]:
    output: "92279e58b5e393be"
    quantities:
      void_ratio: 0.9994582910017491
  pack[f=0.1]:
    output: "609e7bf233795724"
    quantities:
      void_ratio: 0.7785620142448411
  report:
    output: "d26bb4bb9e0cef12"
    quantities:
      /compared/run: [0.9994582910017491, .nan, 0.7785620142448411, .nan, .nan, .nan, .nan, .nan, .nan, 0.9195594983792794, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan]
      /figures/series: [2, 2, 1, 4, 2, 4, 4, 2, 6, 6, 2]
      /peaks/peak_stress_ratio: [1.0155396479063161, 0.7916950505006123, 0.9195594983792794, 0.8651451000951855, 1.2511501093448343, 0.9675062919784099, 1.0636857485094597, 0.8736216608296133]
  shear[f=0.0,p=100]:
    output: "81903bc6142ac81c"
    quantities:
      peak_axial_strain: 0.15008316238417316
      peak_stress_ratio: 0.7916950505006123
  shear[f=0.0,p=200]:
    output: "b689369cb60f5467"
    quantities:
      peak_axial_strain: 0.050027720794815565
      peak_stress_ratio: 0.9195594983792794
  shear[f=0.0,p=400]:
    output: "9ec6daa51f310096"
    quantities:
      peak_axial_strain: 0.03601995897213639
      peak_stress_ratio: 0.8651451000951855
  shear[f=0.0,p=50]:
    output: "74dcc526bc26afbf"
    quantities:
      peak_axial_strain: 0.04002217663577591
      peak_stress_ratio: 1.0155396479063161
  shear[f=0.1,p=100]:
    output: "a3f7587da6d9a1b1"
    quantities:
      peak_axial_strain: 0.07200371452214618
      peak_stress_ratio: 0.9675062919784099
  shear[f=0.1,p=200]:
    output: "646c205b44adef18"
    quantities:
      peak_axial_strain: 0.11000567496173612
      peak_stress_ratio: 1.0636857485094597
  shear[f=0.1,p=400]:
    output: "65586c5650140ced"
    quantities:
      peak_axial_strain: 0.17400897676014804
      peak_stress_ratio: 0.8736216608296133
  shear[f=0.1,p=50]:
    output: "469bed98105a927d"
    quantities:
      peak_axial_strain: 0.10400536541866004
      peak_stress_ratio: 1.2511501093448343
