# Sourced by the scripts that made the results committed before the poured,
# polydisperse model: the keys that pin their runs to the model they were
# made with (lattice fill, monodisperse grains, the paper's S_t, dt = 1e-5 s), so that a
# rerun remakes those results, not new ones. The keys' defaults and the case
# files are now the poured model (data/run_pour.sh).
first_model=(--fill.method lattice --light.diameter_spread 0 --heavy.diameter_spread 0 --contact.tangential paper --run.dt 1e-5 --run.skin 0.0004)
