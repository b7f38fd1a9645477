# Materials of the simulated world (issue 5). Read by grounded::sim::load_materials.
#
# friction     Coulomb coefficient mu (dContactApprox1); a pair uses sqrt(mu_a * mu_b)
# restitution  coefficient of restitution; a pair uses the smaller one (Gazebo's rule). Hard materials
#              bounce as hard objects do (hard plastic, metal, ceramic about 0.55-0.6, a tennis ball
#              0.75); soft ones (wicker, styrofoam, foam) absorb the impact. With restitution too low a
#              block dropped on a flipped bucket stops dead on its flat bottom, where the thesis's block
#              fell on the table (thesis section 5.2).
# density      kg/m^3 of the solid material (used where a data file gives no mass)
# stiffness    contact spring kp in N/m; a pair combines in series (1/kp = 1/kp_a + 1/kp_b)
# damping      contact damper kd in N*s/m; a pair adds them (parallel)
#              ERP/CFM are recomputed from kp, kd and the step (ERP = h kp/(h kp + kd), CFM = 1/(h kp + kd))
# sound        modal parameters (grounded::sim::SoundMaterial, see sim/sound/contact_event.h):
#              f0_hz at 0.1 m reference size, damping in 1/s, gain, number of modes.
# Values are plausible estimates (handbook friction pairs, loss factors of
# /work/shared/reference/sim-and-wam.md section 4), not measurements of the thesis's objects.
materials:
  plastic:    {friction: 0.45, restitution: 0.60, density: 950,  stiffness: 2.0e6, damping: 2.0e3,
               sound: {f0_hz: 900,  damping: 45,  gain: 0.6, modes: 12}}
  metal:      {friction: 0.35, restitution: 0.55, density: 7800, stiffness: 1.0e7, damping: 2.0e3,
               sound: {f0_hz: 650,  damping: 4,   gain: 0.9, modes: 24}}
  wicker:     {friction: 0.60, restitution: 0.15, density: 500,  stiffness: 3.0e5, damping: 2.0e3,
               sound: {f0_hz: 350,  damping: 250, gain: 0.35, modes: 8}}
  styrofoam:  {friction: 0.55, restitution: 0.10, density: 40,   stiffness: 1.0e5, damping: 1.5e3,
               sound: {f0_hz: 250,  damping: 400, gain: 0.15, modes: 4}}
  foam:       {friction: 0.70, restitution: 0.10, density: 30,   stiffness: 5.0e4, damping: 1.0e3,
               sound: {f0_hz: 200,  damping: 500, gain: 0.10, modes: 3}}
  terracotta: {friction: 0.60, restitution: 0.45, density: 1900, stiffness: 5.0e6, damping: 3.0e3,
               sound: {f0_hz: 1100, damping: 60,  gain: 0.7, modes: 12}}
  ceramic:    {friction: 0.50, restitution: 0.55, density: 2300, stiffness: 8.0e6, damping: 3.0e3,
               sound: {f0_hz: 1400, damping: 20,  gain: 0.8, modes: 16}}
  rubber:     {friction: 1.00, restitution: 0.75, density: 1100, stiffness: 2.0e5, damping: 1.0e3,
               sound: {f0_hz: 300,  damping: 300, gain: 0.3, modes: 4}}
  wood:       {friction: 0.50, restitution: 0.25, density: 700,  stiffness: 5.0e6, damping: 3.0e3,
               sound: {f0_hz: 500,  damping: 80,  gain: 0.5, modes: 8}}
  aluminium:  {friction: 0.40, restitution: 0.30, density: 2700, stiffness: 1.0e7, damping: 3.0e3,
               sound: {f0_hz: 800,  damping: 10,  gain: 0.6, modes: 12}}
