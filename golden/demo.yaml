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
    output: "867074b0dbb02f3d"
    quantities:
      /peaks/peak_stress_ratio: [0.8847394213645722, 0.9484474027954946, 0.8194826244728146, 0.763497109637805, 0.7385010805536298, 1.80495817850978, 1.5267622971809256, 1.3269732451756846, 1.2670688275089752, 1.1608645815889136, 1.6393640409081809, 1.3650749668736943, 1.4210475710135881, 1.4151906574774493, 1.2781734177138586, 1.4920407663828659, 1.4496731039370945, 1.5301954269445575, 1.547574858290319, 1.4385387959284401, 1.4369761411089985, 1.3997615652554154, 1.3426377215760876, 1.248873738812326, 1.3257433849990357, 1.191939284295825, 1.169547449248726, 1.2680781680865598, 1.178053099875047, 1.1221468206756144, 1.425966279340208, 1.3100669046056264, 1.3294956772177235, 1.3765887179262624, 1.4324796361727854]
  micro[f=0.05]:
    output: "dd62a13b3b129276"
  micro[f=0.0]:
    output: "6889702040651e42"
  micro[f=0.10]:
    output: "24beaec1a400b729"
  micro[f=0.15]:
    output: "2c65a53313e3ecb0"
  micro[f=0.20]:
    output: "d60af6d711a913c1"
  micro[f=0.25]:
    output: "90085da2a5bff700"
  micro[f=0.30]:
    output: "18d84b431e33c293"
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
    output: "8fb24606c0e6899e"
    quantities:
      peak_stress_ratio: 0.7385010805536298
  shear[f=0.0,p=100]:
    output: "be3473038d453ac1"
    quantities:
      peak_stress_ratio: 0.8194826244728146
  shear[f=0.0,p=10]:
    output: "1b918c6f28a9f52e"
    quantities:
      peak_stress_ratio: 0.8847394213645722
  shear[f=0.0,p=300]:
    output: "fe8e10bf9b22330c"
    quantities:
      peak_stress_ratio: 0.763497109637805
  shear[f=0.0,p=50]:
    output: "bcec7ab7035d24e5"
    quantities:
      peak_stress_ratio: 0.9484474027954946
  shear[f=0.05,p=1000]:
    output: "20fc005e0506c501"
    quantities:
      peak_stress_ratio: 1.1608645815889136
  shear[f=0.05,p=100]:
    output: "62a174f932fd6a95"
    quantities:
      peak_stress_ratio: 1.3269732451756846
  shear[f=0.05,p=10]:
    output: "1536db137d326e14"
    quantities:
      peak_stress_ratio: 1.80495817850978
  shear[f=0.05,p=300]:
    output: "fe06bd7f8c468121"
    quantities:
      peak_stress_ratio: 1.2670688275089752
  shear[f=0.05,p=50]:
    output: "6ef23c249ccbcacb"
    quantities:
      peak_stress_ratio: 1.5267622971809256
  shear[f=0.10,p=1000]:
    output: "e8d5f7bc4da0e4b1"
    quantities:
      peak_stress_ratio: 1.2781734177138586
  shear[f=0.10,p=100]:
    output: "3854b9a565f8e975"
    quantities:
      peak_stress_ratio: 1.4210475710135881
  shear[f=0.10,p=10]:
    output: "b2ac7a8bf0a4ab4d"
    quantities:
      peak_stress_ratio: 1.6393640409081809
  shear[f=0.10,p=300]:
    output: "4deb461cdd0975a5"
    quantities:
      peak_stress_ratio: 1.4151906574774493
  shear[f=0.10,p=50]:
    output: "315a9a5aa6d99353"
    quantities:
      peak_stress_ratio: 1.3650749668736943
  shear[f=0.15,p=1000]:
    output: "44d51bd1615f1254"
    quantities:
      peak_stress_ratio: 1.4385387959284401
  shear[f=0.15,p=100]:
    output: "ac209e278deb098a"
    quantities:
      peak_stress_ratio: 1.5301954269445575
  shear[f=0.15,p=10]:
    output: "4977d9513aedc65b"
    quantities:
      peak_stress_ratio: 1.4920407663828659
  shear[f=0.15,p=300]:
    output: "43065ee714037c11"
    quantities:
      peak_stress_ratio: 1.547574858290319
  shear[f=0.15,p=50]:
    output: "c4685293ae72eec8"
    quantities:
      peak_stress_ratio: 1.4496731039370945
  shear[f=0.20,p=1000]:
    output: "f71b1869348ce11e"
    quantities:
      peak_stress_ratio: 1.3257433849990357
  shear[f=0.20,p=100]:
    output: "3280e6cf137428b2"
    quantities:
      peak_stress_ratio: 1.3426377215760876
  shear[f=0.20,p=10]:
    output: "e994fa47c94252bf"
    quantities:
      peak_stress_ratio: 1.4369761411089985
  shear[f=0.20,p=300]:
    output: "4b8da75644eed4cc"
    quantities:
      peak_stress_ratio: 1.248873738812326
  shear[f=0.20,p=50]:
    output: "2d3b838a5e421dd3"
    quantities:
      peak_stress_ratio: 1.3997615652554154
  shear[f=0.25,p=1000]:
    output: "758ea24de8496eb9"
    quantities:
      peak_stress_ratio: 1.1221468206756144
  shear[f=0.25,p=100]:
    output: "3cdc25e0517b8c52"
    quantities:
      peak_stress_ratio: 1.2680781680865598
  shear[f=0.25,p=10]:
    output: "442990ddda003799"
    quantities:
      peak_stress_ratio: 1.191939284295825
  shear[f=0.25,p=300]:
    output: "6abc90e337906a7f"
    quantities:
      peak_stress_ratio: 1.178053099875047
  shear[f=0.25,p=50]:
    output: "19d0dc4fd77cd55a"
    quantities:
      peak_stress_ratio: 1.169547449248726
  shear[f=0.30,p=1000]:
    output: "b50f02df2205a123"
    quantities:
      peak_stress_ratio: 1.4324796361727854
  shear[f=0.30,p=100]:
    output: "c2d25a9d37bda086"
    quantities:
      peak_stress_ratio: 1.3294956772177235
  shear[f=0.30,p=10]:
    output: "b3e5477a74866c6f"
    quantities:
      peak_stress_ratio: 1.425966279340208
  shear[f=0.30,p=300]:
    output: "f9cc0ef88e1433ad"
    quantities:
      peak_stress_ratio: 1.3765887179262624
  shear[f=0.30,p=50]:
    output: "dab587995ac57c71"
    quantities:
      peak_stress_ratio: 1.3100669046056264
