# blessed by `triax bless`: the reference `triax check` compares with

runs:
  consolidate[f=0.0]:
    output: "e17ff03b1280d25f"
    quantities:
      /consolidation/void_ratio: [0.9899593198072725, 0.9848237866188312, 0.9752751107555693, 0.9580047209199255]
  consolidate[f=0.1]:
    output: "ddb6d1b70b184beb"
    quantities:
      /consolidation/void_ratio: [0.8103085308554772, 0.8059638407277877, 0.7975230482147238, 0.7813470473189063]
  fit:
    output: "969c7b0b7268b4f5"
    quantities:
      /peaks/peak_stress_ratio: [1.2300611257691298, 0.9537307024302288, 1.0306627130466313, 0.8251210002318315, 1.2963949272970825, 1.1630188595834479, 0.8706416837411544, 1.0761380008224573]
  micro[f=0.0]:
    output: "f7088c24de92f80f"
    quantities:
      /summary/skeleton_void_ratio: [1.0946940208497604, 1.089288196440875, 1.008754349920918, 0.9580047209199255, 1.5190804645502454, 2.13173401221739, 1.6288278903128213, 1.2111239022113303, 1.22451710612369, 1.4490363602273044, 1.0927260796734892, 1.2653747743364407, 1.5227717220273214, 1.0961399321374865, 1.0989506478925686, 1.1220785196195329]
  micro[f=0.1]:
    output: "a30f889fcda405c1"
    quantities:
      /summary/skeleton_void_ratio: [1.1528947885062155, 1.1477279008878067, 1.0640556638138352, 1.0454811224192029, 1.5218498166030408, 1.6385814757111867, 1.5746876309203177, 1.5606430468861154, 1.1904750211331538, 1.4424365409640558, 1.44074583793833, 1.2579458473071, 1.0402929321180208, 1.1010397964515408, 1.1733962308999693, 1.0126426109987927]
  pack[f=0.0]:
    output: "2cf28e8e7d955211"
    quantities:
      void_ratio: 0.9941031320771296
  pack[f=0.1]:
    output: "5f2d10ad2339036f"
    quantities:
      void_ratio: 0.8139174885063208
  report:
    output: "951bd0187ad56d0d"
    quantities:
      /compared/run: [0.9941031320771296, .nan, 0.8139174885063208, .nan, .nan, .nan, .nan, .nan, .nan, 1.0306627130466313, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan, .nan]
      /figures/series: [4, 2, 2, 1, 4, 2, 4, 4, 4, 6, 6, 8, 6, 2]
      /peaks/peak_stress_ratio: [1.2300611257691298, 0.9537307024302288, 1.0306627130466313, 0.8251210002318315, 1.2963949272970825, 1.1630188595834479, 0.8706416837411544, 1.0761380008224573]
  shear[f=0.0,p=100]:
    output: "fb7ba26bc4a7cc14"
    quantities:
      peak_axial_strain: 0.03401885014124692
      peak_stress_ratio: 0.9537307024302288
  shear[f=0.0,p=200]:
    output: "75acf70865b6d9be"
    quantities:
      peak_axial_strain: 0.14608094472279307
      peak_stress_ratio: 1.0306627130466313
  shear[f=0.0,p=400]:
    output: "379f24fd30ca27c7"
    quantities:
      peak_axial_strain: 0.054029938458279345
      peak_stress_ratio: 0.8251210002318315
  shear[f=0.0,p=50]:
    output: "182d6c334f5af878"
    quantities:
      peak_axial_strain: 0.09205100626253428
      peak_stress_ratio: 1.2300611257691298
  shear[f=0.1,p=100]:
    output: "5e3b54032db601a4"
    quantities:
      peak_axial_strain: 0.1040053654203116
      peak_stress_ratio: 1.1630188595834479
  shear[f=0.1,p=200]:
    output: "8c6d3d2d11702b99"
    quantities:
      peak_axial_strain: 0.120006190875481
      peak_stress_ratio: 0.8706416837411544
  shear[f=0.1,p=400]:
    output: "e82515c55efd12a3"
    quantities:
      peak_axial_strain: 0.09000464315170388
      peak_stress_ratio: 1.0761380008224573
  shear[f=0.1,p=50]:
    output: "69ce6ac8a1e5459e"
    quantities:
      peak_axial_strain: 0.09000464314959088
      peak_stress_ratio: 1.2963949272970825
