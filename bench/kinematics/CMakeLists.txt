# Inverse kinematics of the WAM (issue 6): hal::kinematics (Orocos KDL) beside the sim's damped
# least squares that the bindings used before.
grounded_add_bench(bench_kinematics SOURCES kinematics_bench.cc LIBS grounded_kinematics)
