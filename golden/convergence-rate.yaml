# blessed by `triax bless`: the reference `triax check` compares with

runs:
  consolidate[f=0.0]:
    output: "3710fc80fff893ac"
  consolidate[f=0.20]:
    output: "22c4356963644561"
  consolidate_small[f=0.20,cell=4]:
    output: "6be0508dd0dd42b8"
  pack[f=0.0]:
    output: "68458f63d9c830bc"
    quantities:
      void_ratio: 0.7478163858362132
  pack[f=0.20]:
    output: "93fb830cb7b7561e"
    quantities:
      void_ratio: 0.41685592130443955
  pack_small[f=0.20,cell=4]:
    output: "c5c3fe3860d701eb"
  report:
    output: "82e17ceefa45800c"
    quantities:
      /groups/peak_stress_ratio: [1.5437159440254182, 1.4856205781209708, 1.5048667266804763, 1.4257641470246776, 1.417057739744014, 1.2050087882765952, 1.1536068376018844, 1.1848552978424332, 1.1762311527442337, 1.1379254700195098, 1.257427959546665, 1.2814534505028228, 1.3091789723524248, 1.1462014290616773, 1.3714150373355993, 1.2234315432539902, 1.1141528285156026, 1.2860447997359843, 1.0413875404348012, 1.2519404909974656, 1.1742581753618127, 1.2840918632067035, 1.232895287899022, 1.2141338091930718]
  shear[f=0.0,p=10,i=1.0e-3]:
    output: "3aae6d2e458ad3e6"
    quantities:
      peak_stress_ratio: 1.5437159440254182
  shear[f=0.0,p=10,i=1.0e-4]:
    output: "863e2b86ccb49ca0"
    quantities:
      peak_stress_ratio: 1.5048667266804763
  shear[f=0.0,p=10,i=3.0e-4]:
    output: "1910edf7622082ed"
    quantities:
      peak_stress_ratio: 1.4856205781209708
  shear[f=0.0,p=100,i=1.0e-3]:
    output: "754c6ede2ce4b38c"
    quantities:
      peak_stress_ratio: 1.2050087882765952
  shear[f=0.0,p=100,i=1.0e-4]:
    output: "292308aa818970c6"
    quantities:
      peak_stress_ratio: 1.1848552978424332
  shear[f=0.0,p=100,i=3.0e-4]:
    output: "bb2e9e40f50d7f6b"
    quantities:
      peak_stress_ratio: 1.1536068376018844
  shear[f=0.20,p=10,i=1.0e-3]:
    output: "486e19ebef930d81"
    quantities:
      peak_stress_ratio: 1.3714150373355993
  shear[f=0.20,p=10,i=1.0e-4]:
    output: "ef38748935c98a98"
    quantities:
      peak_stress_ratio: 1.1141528285156026
  shear[f=0.20,p=10,i=3.0e-4]:
    output: "8f893d9303f4e425"
    quantities:
      peak_stress_ratio: 1.2234315432539902
  shear[f=0.20,p=100,i=1.0e-3]:
    output: "248d260665886e71"
    quantities:
      peak_stress_ratio: 1.2840918632067035
  shear[f=0.20,p=100,i=1.0e-4]:
    output: "5501350ea47fb832"
    quantities:
      peak_stress_ratio: 1.2141338091930718
  shear[f=0.20,p=100,i=3.0e-4]:
    output: "d917d0afac6f30d2"
    quantities:
      peak_stress_ratio: 1.232895287899022
  shear_f0_slowest[f=0.0,p=10,i=1.0e-5]:
    output: "fae398c0e5c920cf"
  shear_f0_slowest[f=0.0,p=100,i=1.0e-5]:
    output: "f85c4918c7db57f1"
  shear_slowest[f=0.0,p=10,i=3.0e-5]:
    output: "d79b761024c29af4"
    quantities:
      peak_stress_ratio: 1.4257641470246776
  shear_slowest[f=0.0,p=100,i=3.0e-5]:
    output: "2496bf9e996e1f72"
    quantities:
      peak_stress_ratio: 1.1762311527442337
  shear_small[f=0.20,cell=4,p=10,i=1.0e-3]:
    output: "bfebc959689f7439"
  shear_small[f=0.20,cell=4,p=10,i=1.0e-4]:
    output: "5d974c06822d366b"
  shear_small[f=0.20,cell=4,p=10,i=3.0e-4]:
    output: "110f6cb37b4890f6"
  shear_small[f=0.20,cell=4,p=10,i=3.0e-5]:
    output: "9597cf7e1eceaf6f"
  shear_small[f=0.20,cell=4,p=100,i=1.0e-3]:
    output: "3d04444fa14c95fc"
  shear_small[f=0.20,cell=4,p=100,i=1.0e-4]:
    output: "c74b06290e6f9022"
  shear_small[f=0.20,cell=4,p=100,i=3.0e-4]:
    output: "d4e4fdecb3caff05"
  shear_small[f=0.20,cell=4,p=100,i=3.0e-5]:
    output: "aa087403e67005a9"
