# blessed by `triax bless`: the reference `triax check` compares with

runs:
  consolidate[f=0.0]:
    output: "36ce97a46876fde3"
    quantities:
      /consolidation/void_ratio: [0.991744978873058, 0.9871712649111883, 0.9782510848659443, 0.9612613960600972]
  consolidate[f=0.1]:
    output: "53b80d33185fe7d3"
    quantities:
      /consolidation/void_ratio: [0.8764951788079978, 0.8713365893837299, 0.8617959503707858, 0.842907399097722]
  fit:
    output: "0079e1addd87d5e9"
    quantities:
      /peaks/peak_stress_ratio: [1.174993653428255, 0.986341731698026, 1.1102084589070746, 1.1065525079850378, 1.330663126251623, 1.099459367693128, 1.1449166543265747, 0.9528563904441163]
  micro[f=0.0]:
    output: "d904fafd9f190753"
    quantities:
      /summary/skeleton_void_ratio: [1.0255033683454828, 0.9871712649111883, 0.9782510848659443, 0.9612613960600972, 1.4050025236919048, 1.5958368231309774, 2.1442252389733047, 1.3019808765150465, 1.5248083145447953, 1.407711361966445, 1.2246460684658829, 1.3125268803515155, 1.3370336491640562, 1.0343830358535675, 0.9581340350507852, 1.078478719868532]
  micro[f=0.1]:
    output: "5dd17ceb90e0e6a8"
    quantities:
      /summary/skeleton_void_ratio: [1.3155017142781082, 1.2267131140268697, 1.138434271933278, 1.153844391112013, 1.499894846905188, 2.198083218358923, 1.5164554319594392, 1.6409603101142236, 1.4825057730017366, 1.536580822850428, 1.5168340829321596, 1.3660662498345806, 1.6395295912492258, 1.2994532890574508, 1.1369498523638566, 1.1785104601712366]
  pack[f=0.0]:
    output: "43c84564d98395f0"
    quantities:
      void_ratio: 0.9955166434056638
  pack[f=0.1]:
    output: "d7d66dad96586439"
    quantities:
      void_ratio: 0.880770666552763
  report:
    output: "8a4ffc2550c36744"
    quantities:
      /compared/run: [0.9955166434056638, .nan, 0.880770666552763, .nan, .nan, .nan, .nan, .nan, .nan, 1.1102084589070746, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan]
      /figures/series: [2, 2, 1, 4, 2, 4, 4, 3, 6, 6, 2, 4]
      /peaks/peak_stress_ratio: [1.174993653428255, 0.986341731698026, 1.1102084589070746, 1.1065525079850378, 1.330663126251623, 1.099459367693128, 1.1449166543265747, 0.9528563904441163]
  shear[f=0.0,p=100]:
    output: "67378995a20b2e56"
    quantities:
      peak_axial_strain: 0.10605876808599557
      peak_stress_ratio: 0.986341731698026
  shear[f=0.0,p=200]:
    output: "25d795af182a9362"
    quantities:
      peak_axial_strain: 0.1220676387398096
      peak_stress_ratio: 1.1102084589070746
  shear[f=0.0,p=400]:
    output: "94ca76102bdd6a1a"
    quantities:
      peak_axial_strain: 0.11806542107807202
      peak_stress_ratio: 1.1065525079850378
  shear[f=0.0,p=50]:
    output: "8babe89d692b5ce7"
    quantities:
      peak_axial_strain: 0.10405765925340409
      peak_stress_ratio: 1.174993653428255
  shear[f=0.1,p=100]:
    output: "fa138af1dcfb6c1e"
    quantities:
      peak_axial_strain: 0.1360070163178663
      peak_stress_ratio: 1.099459367693128
  shear[f=0.1,p=200]:
    output: "bb8c63dcf68659ae"
    quantities:
      peak_axial_strain: 0.14200732586967155
      peak_stress_ratio: 1.1449166543265747
  shear[f=0.1,p=400]:
    output: "c2849d0414b437d9"
    quantities:
      peak_axial_strain: 0.19801021494334942
      peak_stress_ratio: 0.9528563904441163
  shear[f=0.1,p=50]:
    output: "ebd65b7475a7acb2"
    quantities:
      peak_axial_strain: 0.1160059845112874
      peak_stress_ratio: 1.330663126251623
