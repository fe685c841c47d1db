# --plot FILE.png|svg on the dynamics and analysis commands (issue 7, item 1), and progress
# lines from long loops when stderr is not a terminal (issue 7, item 3).
set(fig_dir ${CMAKE_CURRENT_BINARY_DIR}/figures)
set(fig_examples ${PROJECT_SOURCE_DIR}/examples/data)
set(fig_cases ${PROJECT_SOURCE_DIR}/examples/cases)
# A PNG that is a real, drawn image (a blank 800 x 500 PNG compresses to a few kB), and an SVG
# whose root element is <svg> with drawn paths.
set(fig_check_png "import sys; b = open(sys.argv[1], 'rb').read(); assert b[:8] == b'\\x89PNG\\r\\n\\x1a\\n', 'not a PNG'; w = int.from_bytes(b[16:20], 'big'); h = int.from_bytes(b[20:24], 'big'); assert w >= 400 and h >= 300, (w, h); assert len(b) > 15000, len(b); print('png ok', w, h)")
set(fig_check_svg "import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); assert r.tag.endswith('svg'), r.tag; n = sum(1 for e in r.iter() if e.tag.endswith('path')); assert n > 20, n; print('svg ok', n)")

# capsize_plot_tests(NAME ARGS...): the command with --plot NAME.png, with --plot NAME.svg (each
# file checked), and with --plot NAME.pdf (exit 2 before any work).
function(capsize_plot_tests name)
  foreach(ext png svg)
    add_test(NAME cli.${name}_plot_${ext}
             COMMAND bash -c "rm -f \"$1\" && \"$2\" \"\${@:4}\" --plot \"$1\" >/dev/null 2>err-${name}-${ext}.txt && grep -q 'wrote plot' err-${name}-${ext}.txt && python3 -c \"$3\" \"$1\""
                     _ ${fig_dir}/${name}.${ext} $<TARGET_FILE:capsize> "${fig_check_${ext}}" ${ARGN}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(cli.${name}_plot_${ext} PROPERTIES LABELS "cli;unit" TIMEOUT 300 PASS_REGULAR_EXPRESSION "${ext} ok")
  endforeach()
  capsize_cli_test(${name}_plot_bad_extension 2 "expected a file name ending in .png or .svg" err ${ARGN} --plot ${fig_dir}/${name}.pdf)
endfunction()

capsize_plot_tests(roll_decay_analyze roll-decay analyze ${fig_examples}/roll-decay-synthetic.csv --offset final)
capsize_plot_tests(roll_decay_simulate roll-decay simulate --omega-phi 4.4 --alpha 0.2 --phi0 20 --duration 5
                   --out ${fig_dir}/decay-sim.csv)
set(fig_pr_case --length 3.305 --kxx 0.133 --gm 0.038 --gz-normalized=-0.6 --gm-mean 0.0335 --gm-amp 0.012 --alpha 0.25 --gamma 0.1)
capsize_plot_tests(parametric_roll_sweep parametric-roll sweep ${fig_pr_case} --fr 0.3:0.44:0.02 --direction both --method both)
capsize_plot_tests(parametric_roll_simulate parametric-roll simulate ${fig_pr_case} --fr 0.38 --duration 40)
capsize_plot_tests(broaching_simulate broaching simulate ${fig_cases}/onrt-broaching.yaml --fr 0.3 --course 20)
capsize_plot_tests(broaching_map broaching map ${fig_cases}/onrt-broaching-map.yaml --fr 0.25:0.4:0.15 --course 0:20:20
                   --phases 1 --out ${fig_dir}/bmap)
capsize_plot_tests(broaching_equilibria broaching equilibria ${fig_cases}/onrt-broaching.yaml --fr 0.3:0.45:0.05 --course 0)
capsize_plot_tests(harmonics harmonics ${fig_examples}/parametric-roll-forces.csv --column X --column Y --base-frequency 1.2
                   --orders 0.5,1,1.5,2,2.5 --spectrum)
capsize_plot_tests(compare compare ${fig_examples}/table7-10-efd.csv ${fig_examples}/table7-10-cfd.csv --column N_v --column N_vvv)
capsize_plot_tests(captive_drift captive fit --test static-drift ${fig_examples}/onrt-static-drift.csv --ship ${ships}/onrt.yaml)
capsize_plot_tests(captive_resistance captive fit --test resistance ${fig_examples}/onrt-resistance.csv --ship ${ships}/onrt.yaml)
capsize_cli_test(parametric_roll_sweep_plot_json 0 "\"plot\": \".*sweep-json.svg\"" json parametric-roll sweep ${fig_pr_case}
                 --fr 0.3:0.34:0.02 --method averaging --json --plot ${fig_dir}/sweep-json.svg)

# Progress: plain lines on a stderr that is not a terminal, at the pace CAPSIZE_PROGRESS_INTERVAL
# sets (0: every item), ending with "N of N done"; stdout stays one JSON document.
function(capsize_progress_test name line final)
  add_test(NAME cli.${name}
           COMMAND bash -c "CAPSIZE_PROGRESS=lines CAPSIZE_PROGRESS_INTERVAL=0 \"$1\" \"\${@:4}\" 2>err-${name}.txt >out-${name}.txt && grep -Eq -- \"$2\" err-${name}.txt && grep -Eq -- \"$3\" err-${name}.txt && echo progress ok || cat err-${name}.txt"
                   _ $<TARGET_FILE:capsize> "${line}" "${final}" ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli.${name} PROPERTIES LABELS "cli;unit" TIMEOUT 300 PASS_REGULAR_EXPRESSION "progress ok")
endfunction()
capsize_progress_test(progress_sweep_lines "^capsize: parametric-roll sweep \\(Poincare\\): [0-9]+% \\([0-9]+/16\\), [0-9:]+ elapsed, ETA [0-9:]+$"
                      "^capsize: parametric-roll sweep \\(Poincare\\): 16 of 16 done in [0-9:]+$"
                      parametric-roll sweep ${fig_pr_case} --fr 0.3:0.44:0.02 --direction both --json)
capsize_progress_test(progress_map_lines "^capsize: broaching map: [0-9]+% \\([0-9]+/4\\), [0-9:]+ elapsed, ETA [0-9:]+$"
                      "^capsize: broaching map: 4 of 4 done in [0-9:]+$"
                      broaching map ${fig_cases}/onrt-broaching-map.yaml --fr 0.25:0.4:0.15 --course 0:20:20 --phases 1
                      --threads 1 --out ${fig_dir}/bmap-progress)
add_test(NAME cli.progress_quiet_by_default
         COMMAND bash -c "\"$1\" parametric-roll sweep \"\${@:2}\" --fr 0.3:0.34:0.02 --json 2>&1 >/dev/null | grep -c '%' || true" _
                 $<TARGET_FILE:capsize> ${fig_pr_case})
set_tests_properties(cli.progress_quiet_by_default PROPERTIES LABELS "cli;unit" TIMEOUT 120 PASS_REGULAR_EXPRESSION "^0\n?$")
add_test(NAME cli.progress_bad_mode COMMAND ${expect} 2 "CAPSIZE_PROGRESS: expected auto, bar, lines or quiet, found 'fancy'" err --
         env CAPSIZE_PROGRESS=fancy $<TARGET_FILE:capsize> parametric-roll sweep ${fig_pr_case} --fr 0.3:0.34:0.02)
set_tests_properties(cli.progress_bad_mode PROPERTIES LABELS "cli;unit" TIMEOUT 120)
set(fig_insean ${PROJECT_SOURCE_DIR}/examples/ships/onrt-insean.yaml --ak 0.115 --alpha 0.31 --hull-stations 20 --hull-waterlines 8)
capsize_plot_tests(parametric_roll_3dof_run parametric-roll simulate-3dof --ship ${fig_insean} --fr 0.2 --periods 3)
capsize_plot_tests(parametric_roll_3dof_range parametric-roll simulate-3dof --ship ${fig_insean} --fr 0.1:0.2:0.05 --periods 1)

# verify-grid: three solutions against grid spacing, and a whole curve (examples/data/grid-study.csv).
capsize_plot_tests(verify_grid verify-grid --values 1.0,1.02,1.06 --ratio 1.41421356 --quantity "resistance X [N]")
capsize_plot_tests(verify_grid_table verify-grid --table ${fig_examples}/grid-study.csv --ratio 1.41421356)
capsize_cli_test(verify_grid_plot_json 0 "\"plot\": \".*grid-json.svg\"" json verify-grid --values 1.0,1.02,1.06 --ratio 1.41421356
                 --json --plot ${fig_dir}/grid-json.svg)
# gz: the IMO 2008 IS Code 2.2 verdict in the JSON and under the table.
capsize_cli_test(gz_imo_json 0 "\"area_30_40_m_rad\": \\{" json
                 gz --ship ${ships}/onrt.yaml --heel 0:60:10 --stations 21 --waterlines 9 --json)
capsize_cli_test(gz_imo_table 0 "Froude-scaled to full scale \\(λ = 48.9\\)" out
                 gz --ship ${ships}/onrt.yaml --heel 0:60:10 --stations 21 --waterlines 9)
capsize_plot_tests(gz_imo gz --ship ${ships}/onrt.yaml --heel 0:60:10 --stations 21 --waterlines 9 --flooding-angle 35)

# cfd run: short runs of the dam break (front against Martin & Moyce) and of a floating box
# (heave and roll), each drawn as PNG and SVG.
if(CAPSIZE_WITH_CFD)
  file(READ ${PROJECT_SOURCE_DIR}/examples/cfd/dambreak-2d.yaml fig_dam)
  string(REPLACE "cells: [120, 50]" "cells: [36, 15]" fig_dam "${fig_dam}")
  string(REPLACE "end: 0.2" "end: 0.06" fig_dam "${fig_dam}")
  string(REPLACE ", vtk_interval: 0.05" "" fig_dam "${fig_dam}")
  file(WRITE ${fig_dir}/dambreak-tiny.yaml "${fig_dam}")
  capsize_plot_tests(cfd_dambreak cfd run ${fig_dir}/dambreak-tiny.yaml --out ${fig_dir}/cfd-dam)
  file(READ ${PROJECT_SOURCE_DIR}/examples/cfd/roll-decay-box-2d.yaml fig_box)
  string(REPLACE "cells: [160, 80]" "cells: [40, 20]" fig_box "${fig_box}")
  string(REPLACE "end: 5.0" "end: 0.3" fig_box "${fig_box}")
  file(WRITE ${fig_dir}/roll-box-tiny.yaml "${fig_box}")
  capsize_plot_tests(cfd_body cfd run ${fig_dir}/roll-box-tiny.yaml --out ${fig_dir}/cfd-box)
  foreach(t cli.cfd_dambreak_plot_png cli.cfd_dambreak_plot_svg cli.cfd_dambreak_plot_bad_extension
            cli.cfd_body_plot_png cli.cfd_body_plot_svg cli.cfd_body_plot_bad_extension)
    set_tests_properties(${t} PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endforeach()
endif()
