# hardware/: the real table (CAN, drives, camera, runner) — later issues.
