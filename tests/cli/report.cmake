# capsize report, --plot on ship info, and the demo's report (issue 7).
set(cases ${PROJECT_SOURCE_DIR}/examples/cases)
capsize_cli_test(report_example 0 "report: .*report.html" out report ${cases}/onrt-study.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/report-out)
capsize_cli_test(report_json 0 "\"principal_resonance\"" json report --json ${cases}/onrt-study.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/report-out-json)
capsize_cli_test(report_missing_file 2 "cannot open" err report ${data}/no-such-study.yaml)
capsize_cli_test(report_wrong_kind 2 "kind: 'ship' is not allowed: expected one of study" err report ${ships}/onrt.yaml)
capsize_cli_test(validate_study 0 "ok" out validate ${cases}/onrt-study.yaml)
capsize_cli_test(ship_info_plot_png 0 "wrote plot" err ship info ${ships}/onrt.yaml --plot ${CMAKE_CURRENT_BINARY_DIR}/plots/encounter.png)
capsize_cli_test(ship_info_plot_json 0 "\"plot\"" json ship info --json ${ships}/onrt.yaml --plot ${CMAKE_CURRENT_BINARY_DIR}/plots/encounter-json.png)
capsize_cli_test(ship_info_plot_bad_extension 2 "expected a file name ending in .png or .svg" err
                 ship info ${ships}/onrt.yaml --plot ${CMAKE_CURRENT_BINARY_DIR}/plots/encounter.pdf)
# The quick demo with stdout and stderr in one non-terminal file: the report lines come last and
# each analysis's final progress line stays inside its analysis (tests/cli/demo_order.sh).
add_test(NAME cli.demo_prints_report
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/demo_order.sh $<TARGET_FILE:capsize> ${CMAKE_CURRENT_BINARY_DIR}/demo-report)
set_tests_properties(cli.demo_prints_report PROPERTIES LABELS "cli;unit" TIMEOUT 300 PASS_REGULAR_EXPRESSION "demo order ok")
capsize_cli_test(demo_bad_ship 2 "cannot open" err demo --quick --ship ${data}/no-such-ship.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/demo-bad)
# The full demo (2496 broaching runs; 18 s on the loaded 2-core machine, docs/plots-and-reports.md): label slow, not in CI.
add_test(NAME cli.demo_full_slow COMMAND ${expect} 0 "Report: .*report.html" out -- $<TARGET_FILE:capsize> demo
         --out ${CMAKE_CURRENT_BINARY_DIR}/demo-full WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.demo_full_slow PROPERTIES LABELS "cli;slow" TIMEOUT 600)

# The SVG and the report page are well-formed XML (Python's parser, independent of ours).
add_test(NAME cli.ship_info_plot_svg_well_formed
         COMMAND bash -c "$<TARGET_FILE:capsize> ship info ${ships}/onrt.yaml --plot ${CMAKE_CURRENT_BINARY_DIR}/plots/encounter.svg >/dev/null && python3 -c \"import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); assert r.tag.endswith('svg'), r.tag; print('svg ok')\" ${CMAKE_CURRENT_BINARY_DIR}/plots/encounter.svg")
add_test(NAME cli.report_html_well_formed
         COMMAND bash -c "$<TARGET_FILE:capsize> report ${cases}/onrt-study.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/report-xml >/dev/null 2>&1 && python3 -c \"import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); assert r.tag == 'html'; assert len(r.findall('.//img')) >= 1; print('html ok')\" ${CMAKE_CURRENT_BINARY_DIR}/report-xml/report.html")
set_tests_properties(cli.ship_info_plot_svg_well_formed cli.report_html_well_formed PROPERTIES LABELS "cli;unit" TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "svg ok|html ok")

# capsize plot: CSV time series to stacked time histories.
set(plotdata ${PROJECT_SOURCE_DIR}/tests/data/plot)
capsize_cli_test(plot_csv 0 "plot: .*roll.png" out plot ${plotdata}/roll.csv --plot ${CMAKE_CURRENT_BINARY_DIR}/plots/roll.png)
capsize_cli_test(plot_csv_json 0 "\"rows\": 201" json plot --json ${plotdata}/roll.csv --y phi --plot ${CMAKE_CURRENT_BINARY_DIR}/plots/roll.svg)
capsize_cli_test(plot_csv_missing_column 2 "no column named 'roll'" err plot ${plotdata}/roll.csv --y roll --plot ${CMAKE_CURRENT_BINARY_DIR}/plots/x.png)
capsize_cli_test(plot_csv_needs_output 2 "--plot is required" err plot ${plotdata}/roll.csv)
capsize_cli_test(validate_full_study 0 "ok" out validate ${cases}/onrt-full-study.yaml)
