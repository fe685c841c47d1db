# 3DOF heave-pitch-roll CLI (issue 4, models/heave_pitch_roll.hpp). Short runs on a coarse hull.
set(insean ${PROJECT_SOURCE_DIR}/examples/ships/onrt-insean.yaml)
capsize_cli_test(parametric_roll_3dof_json 0 "\"heave_over_A\"" json
                 parametric-roll simulate-3dof --ship ${insean} --fr 0.2 --ak 0.115 --alpha 0.31 --gamma 0.08 --periods 2
                 --hull-stations 20 --hull-waterlines 8 --out ${CMAKE_CURRENT_BINARY_DIR}/hpr.csv --json)
capsize_cli_test(parametric_roll_3dof_table 0 "roll amp" out
                 parametric-roll simulate-3dof --ship ${insean} --fr 0.1:0.2:0.1 --ak 0.115 --periods 1 --mode frozen
                 --hull-stations 20 --hull-waterlines 8)
capsize_cli_test(parametric_roll_3dof_following_overtaking 2 "omega_e = .* <= 0" err
                 parametric-roll simulate-3dof --ship ${insean} --fr 1.2 --ak 0.115 --heading 180 --hull-stations 20 --hull-waterlines 8)
capsize_cli_test(parametric_roll_3dof_no_hull 2 "has no 'hull' section" err
                 parametric-roll simulate-3dof --ship ${PROJECT_SOURCE_DIR}/tests/data/roll/ship-no-hull.yaml --fr 0.2 --ak 0.115)
capsize_cli_test(parametric_roll_3dof_bad_fr 2 "--fr: expected" err
                 parametric-roll simulate-3dof --ship ${insean} --fr 0.3:0.1 --ak 0.115)
capsize_cli_test(parametric_roll_3dof_quasi_static 0 "\"vertical_mode\": \"quasi-static\"" json
                 parametric-roll simulate-3dof --ship ${insean} --fr 0.2 --ak 0.115 --alpha 0.31 --periods 1 --mode quasi-static
                 --hull-stations 20 --hull-waterlines 8 --json)
capsize_cli_test(parametric_roll_3dof_continuation 0 "\"direction\": \"down\"" json
                 parametric-roll simulate-3dof --ship ${insean} --fr 0.2:0.3:0.1 --ak 0.115 --periods 4 --max-periods 6 --direction both
                 --hull-stations 20 --hull-waterlines 8 --json)
capsize_cli_test(parametric_roll_3dof_assumed 0 "\"vertical_coefficients\": \"assumed\"" json
                 parametric-roll simulate-3dof --ship ${insean} --fr 0.2 --ak 0.115 --periods 1 --vertical-coefficients assumed
                 --hull-stations 20 --hull-waterlines 8 --json)
capsize_cli_test(parametric_roll_3dof_strip 0 "\"b33_N_s_per_m\"" json
                 parametric-roll simulate-3dof --ship ${insean} --fr 0.2 --ak 0.115 --periods 1 --hull-stations 20 --hull-waterlines 8 --json)
