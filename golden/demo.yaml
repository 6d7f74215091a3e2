# blessed by `triax bless`: the reference `triax check` compares with

runs:
  consolidate[f=0.00,cell=11]:
    output: "582a93092c09cc12"
    quantities:
      /consolidation/void_ratio: [0.676666510511473, 0.6668505343035899, 0.6282120092252261]
  consolidate[f=0.10,cell=6]:
    output: "8035dfb26dfe25a1"
    quantities:
      /consolidation/void_ratio: [0.6320812745115061, 0.6206896371588249, 0.5769716260959072]
  consolidate[f=0.20,cell=6]:
    output: "85ca9e1b0eb65316"
    quantities:
      /consolidation/void_ratio: [0.475849010843958, 0.4662188267430196, 0.43278056737710235]
  fit:
    output: "1b1fbce40cdf8025"
    quantities:
      /peaks/peak_stress_ratio: [1.0647596801077484, 1.1031019962651525, 1.2155525289138958, 1.129237666290367, 1.0944316467143818, 1.1737675855676621, 1.1922709339864532, 1.221323065463625, 1.2827505533324748]
  micro[f=0.00,cell=11]:
    output: "6269afa965894919"
    quantities:
      /summary/skeleton_void_ratio: [0.7201568363813955, 0.701954044197212, 0.642417885815782, 1.247019620902637, 1.295621547810337, 1.360837019250807, 0.9653287518614538, 0.9981221378707574, 1.0786655817958852, 0.6587448407365872, 0.6823071063248539, 0.8556988170918599]
  micro[f=0.10,cell=6]:
    output: "4af008f94d980248"
    quantities:
      /summary/skeleton_void_ratio: [0.8750488585065431, 0.8615741142519785, 0.7701268798037534, 1.3180797287676693, 1.324139139113157, 1.4921833652774772, 0.9665369680319371, 1.1201830342361947, 1.1704183199034073, 0.7504173783542272, 0.7426902572973979, 0.9128418444707097]
  micro[f=0.20,cell=6]:
    output: "3530c3b15eec589c"
    quantities:
      /summary/skeleton_void_ratio: [0.8503862782667203, 0.7914761912948612, 0.6576397744492852, 1.0642172351203356, 1.0771775820491325, 1.1183162213774789, 0.8302282817598575, 0.8888558014590673, 1.0485734083095066, 0.6096884730292448, 0.615490240052556, 0.8618968305979062]
  pack[f=0.00,cell=11]:
    output: "7b93e250ed4b9cde"
    quantities:
      void_ratio: 0.6772147626647509
  pack[f=0.10,cell=6]:
    output: "8c1423b4c05d0d3e"
    quantities:
      void_ratio: 0.6327273274654132
  pack[f=0.20,cell=6]:
    output: "ca1335885e1c55c2"
    quantities:
      void_ratio: 0.47641301844128636
  report:
    output: "e159a2be2680774a"
    quantities:
      /figures/series: [4, 3, 3, 2, 4, 3, 6, 6, 3, 6, 6, 6, 6, 14, 2]
  shear[f=0.00,cell=11,p=1000]:
    output: "b9cdec2a260b705f"
    quantities:
      peak_stress_ratio: 1.2155525289138958
  shear[f=0.00,cell=11,p=200]:
    output: "c9b91c4ea35d66ea"
    quantities:
      peak_stress_ratio: 1.1031019962651525
  shear[f=0.00,cell=11,p=20]:
    output: "a4312e625b2389fd"
    quantities:
      peak_stress_ratio: 1.0647596801077484
  shear[f=0.10,cell=6,p=1000]:
    output: "bdec68621b2bb8e8"
    quantities:
      peak_stress_ratio: 1.1737675855676621
  shear[f=0.10,cell=6,p=200]:
    output: "460f6583f360b48b"
    quantities:
      peak_stress_ratio: 1.0944316467143818
  shear[f=0.10,cell=6,p=20]:
    output: "6644ee8f2cda9305"
    quantities:
      peak_stress_ratio: 1.129237666290367
  shear[f=0.20,cell=6,p=1000]:
    output: "d3dc17c022635548"
    quantities:
      peak_stress_ratio: 1.2827505533324748
  shear[f=0.20,cell=6,p=200]:
    output: "9a75497701fab26b"
    quantities:
      peak_stress_ratio: 1.221323065463625
  shear[f=0.20,cell=6,p=20]:
    output: "3190c3f4b133186f"
    quantities:
      peak_stress_ratio: 1.1922709339864532
