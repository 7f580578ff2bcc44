# Head-on collision of two equal grains (density ${rho}), relative approach 0.5 m/s,
# no gravity.  Included by collision_glass.in / collision_steel.in.
units           si
atom_style      sphere
atom_modify     map array
boundary        f f f
comm_modify     vel yes
dimension       3
region          box block -0.02 0.02 -0.02 0.02 -0.02 0.02
create_box      1 box
# initial gap 0.2025 mm = 40.5 steps of approach (mid-step start, so the
# count of force evaluations is not decided by round-off)
create_atoms    1 single -0.00210125 0 0
create_atoms    1 single  0.00210125 0 0
set             type 1 diameter ${d}
set             type 1 density ${rho}
set             atom 1 vx  0.25
set             atom 2 vx -0.25

pair_style      granular
pair_coeff      * * hertz/material ${E} ${e_tsuji} ${nu} tangential mindlin ${kt} ${xgt} ${mu} damping tsuji
neighbor        0.001 bin
neigh_modify    delay 0 every 1 check yes
fix             integ all nve/sphere
timestep        ${dt}

variable        gap  equal sqrt((x[2]-x[1])^2+(y[2]-y[1])^2+(z[2]-z[1])^2)-v_d
variable        vrel equal vx[1]-vx[2]
thermo_style    custom step v_gap v_vrel
thermo_modify   format float %.10g norm no
thermo          1
run             200
