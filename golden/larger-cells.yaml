# blessed by `triax bless`: the reference `triax check` compares with

runs:
  consolidate[f=0.00,cell=15]:
    output: "dee959f7cbdcbbae"
  consolidate[f=0.05,cell=15]:
    output: "0fa73b28e9dd1937"
  consolidate[f=0.05,cell=8]:
    output: "a47896e9e2877716"
  consolidate[f=0.20,cell=15]:
    output: "84015ec20cb1c573"
  consolidate[f=0.20,cell=6]:
    output: "c5385c0800a70ff6"
  pack[f=0.00,cell=15]:
    output: "3c8e2cf0e0d828fa"
    quantities:
      void_ratio: 0.6411645011199854
  pack[f=0.05,cell=15]:
    output: "ad05b3f049fb3639"
    quantities:
      void_ratio: 0.5567760574108703
  pack[f=0.05,cell=8]:
    output: "08d8ceb36123d520"
    quantities:
      void_ratio: 0.6512304973221104
  pack[f=0.20,cell=15]:
    output: "80363935da7c5723"
    quantities:
      void_ratio: 0.37886745170484437
  pack[f=0.20,cell=6]:
    output: "ca1335885e1c55c2"
    quantities:
      void_ratio: 0.47641301844128636
  report:
    output: "a457268f60112a98"
    quantities:
      /groups/peak_stress_ratio: [1.1518263846173327, 1.0586309660880708, 1.1906950825287144, 1.2288544955730387, 1.3898493729204393]
  shear[f=0.00,cell=15]:
    output: "7f682cf7058be0f5"
    quantities:
      peak_stress_ratio: 1.1518263846173327
  shear[f=0.05,cell=15]:
    output: "1b10731799c164af"
    quantities:
      peak_stress_ratio: 1.1906950825287144
  shear[f=0.05,cell=8]:
    output: "4e4a368ab9d7b440"
    quantities:
      peak_stress_ratio: 1.0586309660880708
  shear[f=0.20,cell=15]:
    output: "9a31cfbab3bb9810"
    quantities:
      peak_stress_ratio: 1.3898493729204393
  shear[f=0.20,cell=6]:
    output: "90d05289bfc186bb"
    quantities:
      peak_stress_ratio: 1.2288544955730387
