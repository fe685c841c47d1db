# capsize broaching ... and capsize surf-riding ... end to end (issue 5).
set(bcases ${PROJECT_SOURCE_DIR}/examples/cases)
set(bdata ${PROJECT_SOURCE_DIR}/tests/data/broaching)
capsize_cli_test(broaching_help 0 "simulate" out broaching --help)
capsize_cli_test(broaching_validate_model 0 "ok" out validate ${ships}/onrt-manoeuvring.yaml)
capsize_cli_test(broaching_validate_case 0 "ok" out validate ${bcases}/onrt-broaching.yaml)
capsize_cli_test(broaching_validate_map_case 0 "ok" out validate ${bcases}/onrt-broaching-map.yaml)
capsize_cli_test(broaching_simulate_table 0 "verdict" out broaching simulate ${bcases}/onrt-broaching.yaml)
capsize_cli_test(broaching_simulate_json 0 "\"verdict\": \"(periodic|surf-riding|broaching|capsize|not-identified)\"" json
                 broaching simulate ${bcases}/onrt-broaching.yaml --json --csv ${CMAKE_CURRENT_BINARY_DIR}/broaching-run.csv)
capsize_cli_test(broaching_simulate_periodic 0 "\"verdict\": \"periodic\"" json
                 broaching simulate ${bcases}/onrt-broaching.yaml --fr 0.2 --course 10 --json)
capsize_cli_test(broaching_simulate_surf_riding 0 "\"verdict\": \"surf-riding\"" json
                 broaching simulate ${bcases}/onrt-broaching.yaml --fr 0.4 --course 0 --json)
capsize_cli_test(broaching_steep_wave 2 "steeper than breaking" err broaching simulate ${bdata}/steep-wave.yaml)
capsize_cli_test(broaching_bad_course 2 "course.*\\[-180, 180\\]" err broaching simulate ${bdata}/bad-course.yaml)
capsize_cli_test(broaching_bad_course_option 2 "course" err broaching simulate ${bcases}/onrt-broaching.yaml --course 190)
capsize_cli_test(broaching_zero_fr 2 "Froude number must be > 0" err broaching simulate ${bdata}/zero-fr.yaml)
capsize_cli_test(broaching_missing_coefficients 2 "y_r: required key is missing.*|n_r: required" err
                 broaching simulate ${bdata}/missing-case.yaml)
capsize_cli_test(broaching_missing_all_named 2 "rudders: required key is missing" err validate ${bdata}/missing-coefficients.yaml)
capsize_cli_test(broaching_negative_mass 2 "mass.*expected > 0" err broaching simulate ${bdata}/negative-mass-model.yaml)
capsize_cli_test(surf_riding_threshold_json 0 "\"melnikov\"" json surf-riding threshold --length 1 --mass 1
                 --resistance 0.05,0,0 --thrust 1,0,0 --wave-length 6.283185307 --wave-force 1 --json)
capsize_cli_test(surf_riding_threshold_ship 0 "numerical" out surf-riding threshold --ship ${ships}/onrt-manoeuvring.yaml
                 --wave-length 3.93375 --wave-height 0.1967)
capsize_cli_test(surf_riding_threshold_bad 2 "three comma-separated" err surf-riding threshold --length 1 --mass 1
                 --resistance 0.05,0 --thrust 1,0,0 --wave-length 6.28 --wave-force 1)
# The bundled map example, shortened for CI (a few cells); the full grid is in docs/validation/broaching.md.
capsize_cli_test(broaching_map_json 0 "\"verdict_worst\"" json broaching map ${bcases}/onrt-broaching-map.yaml
                 --fr 0.25:0.4:0.15 --course 0:20:20 --phases 1 --json --out ${CMAKE_CURRENT_BINARY_DIR}/bmap-json)
capsize_cli_test(broaching_map_table 0 "worst verdict" out broaching map ${bcases}/onrt-broaching-map.yaml
                 --fr 0.3 --course 0:10:10 --phases 1 --out ${CMAKE_CURRENT_BINARY_DIR}/bmap-table)
capsize_cli_test(broaching_map_bad_fr 2 "Fr must be > 0" err broaching map ${bcases}/onrt-broaching-map.yaml
                 --fr 0 --course 0 --out ${CMAKE_CURRENT_BINARY_DIR}/bmap-bad)
capsize_cli_test(broaching_map_bad_range 2 "A:B:STEP" err broaching map ${bcases}/onrt-broaching-map.yaml
                 --fr 0.4:0.2:0.1 --out ${CMAKE_CURRENT_BINARY_DIR}/bmap-bad2)
add_test(NAME cli.broaching_map_resume
         COMMAND bash -c "rm -rf bmap-resume && $<TARGET_FILE:capsize> broaching map ${bcases}/onrt-broaching-map.yaml --fr 0.3:0.35:0.05 --course 0 --phases 1 --out bmap-resume 2>/dev/null >/dev/null && $<TARGET_FILE:capsize> broaching map ${bcases}/onrt-broaching-map.yaml --fr 0.3:0.35:0.05 --course 0 --phases 1 --out bmap-resume --resume 2>&1 >/dev/null | grep -q '0 to do, 2 resumed' && echo resumed"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.broaching_map_resume PROPERTIES LABELS "cli;unit" TIMEOUT 120 PASS_REGULAR_EXPRESSION "resumed")
capsize_cli_test(broaching_equilibria_json 0 "\"stability\": \"(attractor|repeller)\"" json
                 broaching equilibria ${bcases}/onrt-broaching.yaml --fr 0.35:0.4:0.05 --course 10 --json)
capsize_cli_test(broaching_equilibria_table 0 "repeller|attractor" out broaching equilibria ${bcases}/onrt-broaching.yaml --fr 0.4)
capsize_cli_test(broaching_estimate_json 0 "Clarke et al. 1983" json broaching estimate ${ships}/onrt-manoeuvring.yaml --json)
# An independent Python transcription of the RHS (bench/broaching_peer.py) must reproduce the
# C++ trajectory with the same RK4 step to round-off (< 1e-8 after 5 s of the ONRT case).
add_test(NAME validation.broaching_python_rhs_matches
         COMMAND python3 ${PROJECT_SOURCE_DIR}/bench/broaching_peer.py $<TARGET_FILE:capsize> ${bcases}/onrt-broaching.yaml --check-only
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(validation.broaching_python_rhs_matches PROPERTIES LABELS "validation" TIMEOUT 120)
capsize_cli_test(broaching_table_wave_forces 0 "\"verdict\": \"periodic\"" json
                 broaching simulate ${bdata}/onrt-table-case.yaml --fr 0.25 --course 10 --json)
# Ikeda roll damping, MMG a_H / x_H and hull Froude-Krylov wave forces (issue 5, estimators).
capsize_cli_test(broaching_estimate_roll_damping 0 "\"alpha_1_s\"" json broaching estimate ${ships}/onrt-manoeuvring.yaml --json)
capsize_cli_test(broaching_estimate_ikeda_table 0 "Ikeda roll damping at 10 deg" out broaching estimate ${ships}/onrt-manoeuvring.yaml
                 --fr 0.2 --midship-coefficient 0.94)
capsize_cli_test(broaching_estimate_bad_bilge_keel 2 "bilge keel length and breadth" err broaching estimate
                 ${ships}/onrt-manoeuvring.yaml --bilge-keel-length 1.0)
capsize_cli_test(broaching_validate_hull_fk_case 0 "ok" out validate ${bcases}/onrt-broaching-map-hull-fk.yaml)
capsize_cli_test(broaching_hull_fk_simulate 0 "\"verdict\": \"(periodic|not-identified)\"" json
                 broaching simulate ${bdata}/onrt-hull-fk-case.yaml --json)
capsize_cli_test(broaching_diffraction_simulate 0 "per unit surge speed" json
                 broaching simulate ${bdata}/onrt-diffraction-case.yaml --json)
capsize_cli_test(broaching_validate_diffraction_map_case 0 "ok" out validate ${bcases}/onrt-broaching-map-hull-fk-diffraction.yaml)
capsize_cli_test(broaching_bad_diffraction 2 "diffraction" err broaching simulate ${bdata}/bad-diffraction.yaml)
capsize_cli_test(broaching_ikeda_damping_estimate 0 "damping_alpha +([0-9.e-]+) +\\1 +Ikeda" out
                 broaching estimate ${bdata}/onrt-ikeda-model.yaml --fr 0.35)
capsize_cli_test(broaching_ikeda_damping_both 2 "either damping_alpha and damping_gamma or damping_estimate" err
                 broaching estimate ${bdata}/bad-ikeda-both.yaml)
capsize_cli_test(broaching_no_damping 2 "missing roll.damping_alpha, roll.damping_gamma" err
                 broaching estimate ${bdata}/bad-no-damping.yaml)
capsize_cli_test(broaching_hull_fk_bad_step 2 "heading_step_deg must divide 180" err broaching simulate ${bdata}/bad-hull-fk-step.yaml)
