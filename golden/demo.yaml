# blessed by `triax bless`: the reference `triax check` compares with

runs:
  consolidate[f=0.05]:
    output: "172105bf34306730"
    quantities:
      /consolidation/void_ratio: [0.8970293898045082, 0.8926757218027159, 0.8878449192747239, 0.8671333144717489, 0.8087143660716699]
  consolidate[f=0.0]:
    output: "560c4694d8fff01b"
    quantities:
      /consolidation/void_ratio: [1.057210174460155, 1.0524652875243619, 1.046476656363389, 1.0232803821568615, 0.9600330440440392]
  consolidate[f=0.10]:
    output: "a0241b3879b4c50c"
    quantities:
      /consolidation/void_ratio: [0.8310180385313325, 0.8263987195296604, 0.8211121221831055, 0.8032966808045308, 0.7294726219227063]
  consolidate[f=0.15]:
    output: "7d94673411c8dc56"
    quantities:
      /consolidation/void_ratio: [0.64412978543792, 0.6401110009592162, 0.6352355240903964, 0.6184107321522508, 0.5684868482497781]
  consolidate[f=0.20]:
    output: "4992649b35a624c6"
    quantities:
      /consolidation/void_ratio: [0.6148156807697309, 0.6119498746114114, 0.6084925186388578, 0.5959820151533854, 0.5583055903000722]
  consolidate[f=0.25]:
    output: "3f563f4b0e2f72f0"
    quantities:
      /consolidation/void_ratio: [0.565026508902802, 0.5622814789621369, 0.5591059214193255, 0.5477290886846083, 0.5144484164978818]
  consolidate[f=0.30]:
    output: "f2ae81bd9d6e7cff"
    quantities:
      /consolidation/void_ratio: [0.4664249040886905, 0.46433782743245394, 0.46195504850390773, 0.453495476289172, 0.4302697640085508]
  fit:
    output: "2595b937f25c1dd0"
    quantities:
      /peaks/peak_stress_ratio: [0.9743795929755567, 1.076698156108393, 0.8314376177729312, 0.8113251806223566, 0.7577475350923982, 1.8989676274246918, 1.5397723871536686, 1.414702360555716, 1.2553498065989759, 1.1565749249565402, 1.717368250766615, 1.5265661606192047, 1.5643739510383274, 1.4676094947529756, 1.309671193339277, 1.5487435414979307, 1.4407857989346633, 1.5814383858840855, 1.5835111390077083, 1.4480891914139251, 1.4923211155458205, 1.4315930670281343, 1.3296494552890228, 1.2994516078523421, 1.3637325983726942, 1.2115961559362378, 1.2102450933678939, 1.234708402787601, 1.195946179362235, 1.1551494997607843, 1.4158122563075528, 1.3550412390942346, 1.3637536069793534, 1.4253935064322871, 1.4274747039249267]
  micro[f=0.05]:
    output: "24b685284f95ca5a"
  micro[f=0.0]:
    output: "f13cff88534a00d5"
  micro[f=0.10]:
    output: "e97b5b616a292e7c"
  micro[f=0.15]:
    output: "dbfcacd3d81f3f9d"
  micro[f=0.20]:
    output: "ecc87d6be9e292fd"
  micro[f=0.25]:
    output: "02c09e8fc568b49c"
  micro[f=0.30]:
    output: "12b4eb1fbcbdf320"
  pack[f=0.05]:
    output: "34cd514c44d094f0"
    quantities:
      void_ratio: 0.8970290590352787
  pack[f=0.0]:
    output: "a9d2d80c1db284d9"
    quantities:
      void_ratio: 1.0572099519731424
  pack[f=0.10]:
    output: "386e5e0d1d051c36"
    quantities:
      void_ratio: 0.831018724800598
  pack[f=0.15]:
    output: "2c01873b15a9426d"
    quantities:
      void_ratio: 0.6441284785208481
  pack[f=0.20]:
    output: "e62cf3eac86cf622"
    quantities:
      void_ratio: 0.6148158393939112
  pack[f=0.25]:
    output: "7b8fa6d57746fded"
    quantities:
      void_ratio: 0.5650265131235913
  pack[f=0.30]:
    output: "381e260120a83b53"
    quantities:
      void_ratio: 0.4664251436882509
  shear[f=0.0,p=1000]:
    output: "21a514eba37ed61a"
    quantities:
      peak_stress_ratio: 0.7577475350923982
  shear[f=0.0,p=100]:
    output: "cd5fe3995f6794e1"
    quantities:
      peak_stress_ratio: 0.8314376177729312
  shear[f=0.0,p=10]:
    output: "9889635b536acddb"
    quantities:
      peak_stress_ratio: 0.9743795929755567
  shear[f=0.0,p=300]:
    output: "c80f96df297a82f1"
    quantities:
      peak_stress_ratio: 0.8113251806223566
  shear[f=0.0,p=50]:
    output: "51f5eb6264f32924"
    quantities:
      peak_stress_ratio: 1.076698156108393
  shear[f=0.05,p=1000]:
    output: "27e94162fd231bab"
    quantities:
      peak_stress_ratio: 1.1565749249565402
  shear[f=0.05,p=100]:
    output: "01e0ad0d569506f0"
    quantities:
      peak_stress_ratio: 1.414702360555716
  shear[f=0.05,p=10]:
    output: "8c57927509878d66"
    quantities:
      peak_stress_ratio: 1.8989676274246918
  shear[f=0.05,p=300]:
    output: "25f05e8402fc472a"
    quantities:
      peak_stress_ratio: 1.2553498065989759
  shear[f=0.05,p=50]:
    output: "46ea61c3291e77d2"
    quantities:
      peak_stress_ratio: 1.5397723871536686
  shear[f=0.10,p=1000]:
    output: "40fe133cd9b1ea1d"
    quantities:
      peak_stress_ratio: 1.309671193339277
  shear[f=0.10,p=100]:
    output: "52842351d38438be"
    quantities:
      peak_stress_ratio: 1.5643739510383274
  shear[f=0.10,p=10]:
    output: "d2fec9d9a2f6a959"
    quantities:
      peak_stress_ratio: 1.717368250766615
  shear[f=0.10,p=300]:
    output: "654376bb56f5bce8"
    quantities:
      peak_stress_ratio: 1.4676094947529756
  shear[f=0.10,p=50]:
    output: "7c80c048244ae26e"
    quantities:
      peak_stress_ratio: 1.5265661606192047
  shear[f=0.15,p=1000]:
    output: "097b1bf7b47c99db"
    quantities:
      peak_stress_ratio: 1.4480891914139251
  shear[f=0.15,p=100]:
    output: "0bc4b03eef66e996"
    quantities:
      peak_stress_ratio: 1.5814383858840855
  shear[f=0.15,p=10]:
    output: "0948c0990c5b2e31"
    quantities:
      peak_stress_ratio: 1.5487435414979307
  shear[f=0.15,p=300]:
    output: "cb2552c463219140"
    quantities:
      peak_stress_ratio: 1.5835111390077083
  shear[f=0.15,p=50]:
    output: "8e42928793bac41d"
    quantities:
      peak_stress_ratio: 1.4407857989346633
  shear[f=0.20,p=1000]:
    output: "6a1ce55c27a58cec"
    quantities:
      peak_stress_ratio: 1.3637325983726942
  shear[f=0.20,p=100]:
    output: "9b773eda565246c5"
    quantities:
      peak_stress_ratio: 1.3296494552890228
  shear[f=0.20,p=10]:
    output: "633f92fb5542e3c9"
    quantities:
      peak_stress_ratio: 1.4923211155458205
  shear[f=0.20,p=300]:
    output: "fca61d982c4e5571"
    quantities:
      peak_stress_ratio: 1.2994516078523421
  shear[f=0.20,p=50]:
    output: "5cf2e19717dc8c2f"
    quantities:
      peak_stress_ratio: 1.4315930670281343
  shear[f=0.25,p=1000]:
    output: "a973be5c62dad80f"
    quantities:
      peak_stress_ratio: 1.1551494997607843
  shear[f=0.25,p=100]:
    output: "15bb946b023e49c2"
    quantities:
      peak_stress_ratio: 1.234708402787601
  shear[f=0.25,p=10]:
    output: "eb5d3b8405efb891"
    quantities:
      peak_stress_ratio: 1.2115961559362378
  shear[f=0.25,p=300]:
    output: "d99c56457292ce14"
    quantities:
      peak_stress_ratio: 1.195946179362235
  shear[f=0.25,p=50]:
    output: "081d99c5baba7ee9"
    quantities:
      peak_stress_ratio: 1.2102450933678939
  shear[f=0.30,p=1000]:
    output: "89596951168f35b9"
    quantities:
      peak_stress_ratio: 1.4274747039249267
  shear[f=0.30,p=100]:
    output: "b1d83a007363e63b"
    quantities:
      peak_stress_ratio: 1.3637536069793534
  shear[f=0.30,p=10]:
    output: "6dd1ac9e036c48e2"
    quantities:
      peak_stress_ratio: 1.4158122563075528
  shear[f=0.30,p=300]:
    output: "67e30bb8b85cf8e5"
    quantities:
      peak_stress_ratio: 1.4253935064322871
  shear[f=0.30,p=50]:
    output: "d06e8461451d3b33"
    quantities:
      peak_stress_ratio: 1.3550412390942346
