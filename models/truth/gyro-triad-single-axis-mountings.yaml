# True values for simulating a calibration of gyro-triad-single-axis-mountings (harmonid
# simulate --truth): biases in deg/h, scale-factor errors and misalignments dimensionless,
# levelling errors in rad, every one of them non-zero.
b: [0.5, -0.3, 0.2]
s: [1.0e-3, -2.0e-3, 1.5e-3]
m: [1.0e-3, -5.0e-4, 2.0e-3, -1.0e-3, 5.0e-4, -1.5e-3]
lev: [1.0e-3, -2.0e-3]
