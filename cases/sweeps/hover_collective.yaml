# Collective sweep of the seed rotor in hover (docs/python.md "Sweeps", docs/tutorial.md):
#   rotorsim sweep cases/sweeps/hover_collective.yaml          (a Dask LocalCluster on this machine's cores)
#   rotorsim sweep cases/sweeps/hover_collective.yaml --scheduler tcp://HOST:8786    (a cluster)
# 21 periodic solutions at collective 0 ... 10 deg; results in out/sweeps/hover_collective/results.csv
# (and .parquet): C_T/sigma, mean thrust and power, pitch-link load, flapping, per case.
base: ../seed_rotor_hover_collective.yaml
grid:
  rotor.control.controls.collective_deg: {start: 0.0, stop: 10.0, num: 21}
