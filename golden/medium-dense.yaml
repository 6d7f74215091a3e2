# blessed by `triax bless`: the reference `triax check` compares with

runs:
  consolidate[seed=1]:
    output: "54c8a5ebee30ff5f"
  consolidate[seed=2]:
    output: "51bec6dd3147c617"
  consolidate[seed=3]:
    output: "f888953f556c5d40"
  pack[seed=1]:
    output: "0601ebea15b7ddc5"
    quantities:
      void_ratio: 0.5000120391116482
  pack[seed=2]:
    output: "489e06f3817a50ed"
    quantities:
      void_ratio: 0.4999977573512385
  pack[seed=3]:
    output: "8829615dbaafe4f6"
    quantities:
      void_ratio: 0.49730549847559535
  report:
    output: "7d17880af1bf14f7"
    quantities:
      /groups/peak_stress_ratio: [1.0822590578791715, 1.191275455732053]
  shear[seed=1,p=200]:
    output: "540c8ab0d396afac"
    quantities:
      peak_stress_ratio: 1.2246255497324992
  shear[seed=1,p=20]:
    output: "547d21cdc40ba34f"
    quantities:
      peak_stress_ratio: 1.1311230005473931
  shear[seed=2,p=200]:
    output: "4765b7a263fbedbc"
    quantities:
      peak_stress_ratio: 1.167730639540088
  shear[seed=2,p=20]:
    output: "81707ebbff828935"
    quantities:
      peak_stress_ratio: 1.0387338407405184
  shear[seed=3,p=200]:
    output: "96ccf291b5c3e836"
    quantities:
      peak_stress_ratio: 1.181470177923572
  shear[seed=3,p=20]:
    output: "5b9416240108303d"
    quantities:
      peak_stress_ratio: 1.076920332349603
