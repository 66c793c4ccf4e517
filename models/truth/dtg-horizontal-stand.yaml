# True values for simulating a calibration of dtg-horizontal-stand (harmonid simulate
# --truth): gyro drift in deg/h, stand errors in rad, every one of them non-zero.
w0: 0.5
wX: 0.2
wY: -0.3
wZ: 0.1
wYZ: 0.05
er1: 1.0e-3
er3: 2.0e-3
gP: -1.5e-3
PsiX: 5.0e-4
PsiZ: -1.0e-3
