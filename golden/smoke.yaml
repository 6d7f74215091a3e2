# blessed by `triax bless`: the reference `triax check` compares with

runs:
  consolidate[f=0.0]:
    output: "8e45ab0990980233"
    quantities:
      /consolidation/void_ratio: [0.9899593198072725, 0.9848237866188312, 0.9752751107555693, 0.9580047209199255]
  consolidate[f=0.1]:
    output: "02ab6c86ccdbea76"
    quantities:
      /consolidation/void_ratio: [0.8103085308554772, 0.8059638407277877, 0.7975230482147238, 0.7813470473189063]
  fit:
    output: "7497bdbb2fe8d66a"
    quantities:
      /peaks/peak_stress_ratio: [1.2300611257691298, 0.9537307024302288, 1.0306627130466313, 0.8251210002318315, 1.2963949272970825, 1.1630188595834479, 0.8706416837411544, 1.0761380008224573]
  micro[f=0.0]:
    output: "081c008b99e0ca86"
    quantities:
      /summary/skeleton_void_ratio: [1.0946940208497604, 1.089288196440875, 1.008754349920918, 0.9580047209199255, 1.5190804645502454, 2.13173401221739, 1.6288278903128213, 1.2111239022113303, 1.22451710612369, 1.4490363602273044, 1.0927260796734892, 1.2653747743364407, 1.5227717220273214, 1.0961399321374865, 1.0989506478925686, 1.1220785196195329]
  micro[f=0.1]:
    output: "bc1f574e975ac919"
    quantities:
      /summary/skeleton_void_ratio: [1.1528947885062155, 1.1477279008878067, 1.0640556638138352, 1.0454811224192029, 1.5218498166030408, 1.6385814757111867, 1.5746876309203177, 1.5606430468861154, 1.1904750211331538, 1.4424365409640558, 1.44074583793833, 1.2579458473071, 1.0402929321180208, 1.1010397964515408, 1.1733962308999693, 1.0126426109987927]
  pack[f=0.0]:
    output: "62e9718d720d28b9"
    quantities:
      void_ratio: 0.9941031320771296
  pack[f=0.1]:
    output: "022a9c44aa3c2d67"
    quantities:
      void_ratio: 0.8139174885063208
  report:
    output: "47f211a7fa05dbf4"
    quantities:
      /compared/run: [0.9941031320771296, .nan, 0.8139174885063208, .nan, .nan, .nan, .nan, .nan, .nan, 1.0306627130466313, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan]
      /figures/series: [4, 2, 2, 1, 4, 2, 4, 4, 4, 6, 6, 8, 6, 2]
      /peaks/peak_stress_ratio: [1.2300611257691298, 0.9537307024302288, 1.0306627130466313, 0.8251210002318315, 1.2963949272970825, 1.1630188595834479, 0.8706416837411544, 1.0761380008224573]
  shear[f=0.0,p=100]:
    output: "677bc11b027e59f1"
    quantities:
      peak_axial_strain: 0.03401885014124692
      peak_stress_ratio: 0.9537307024302288
  shear[f=0.0,p=200]:
    output: "5a6fe986191f8f9b"
    quantities:
      peak_axial_strain: 0.14608094472279307
      peak_stress_ratio: 1.0306627130466313
  shear[f=0.0,p=400]:
    output: "1e86742b3cca12a7"
    quantities:
      peak_axial_strain: 0.054029938458279345
      peak_stress_ratio: 0.8251210002318315
  shear[f=0.0,p=50]:
    output: "a9a94fb1113b8b78"
    quantities:
      peak_axial_strain: 0.09205100626253428
      peak_stress_ratio: 1.2300611257691298
  shear[f=0.1,p=100]:
    output: "22b73993f5813895"
    quantities:
      peak_axial_strain: 0.1040053654203116
      peak_stress_ratio: 1.1630188595834479
  shear[f=0.1,p=200]:
    output: "49cfff43e2956e4b"
    quantities:
      peak_axial_strain: 0.120006190875481
      peak_stress_ratio: 0.8706416837411544
  shear[f=0.1,p=400]:
    output: "68dad2d334336cfd"
    quantities:
      peak_axial_strain: 0.09000464315170388
      peak_stress_ratio: 1.0761380008224573
  shear[f=0.1,p=50]:
    output: "20ea599bf33c1e26"
    quantities:
      peak_axial_strain: 0.09000464314959088
      peak_stress_ratio: 1.2963949272970825
