<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="(empty)"
	tests="11"
	failures="6"
	disabled="1"
	skipped="2"
	hostname=""
	time="1"
	timestamp="2026-12-22T04:00:00"
	>
	<testcase name="layering" classname="layering" time="0.01" status="run">
		<system-out></system-out>
	</testcase>
	<testcase name="snapshot_basin_beta20_unicycle" classname="snapshot_basin_beta20_unicycle" time="0.01" status="fail">
		<failure message=""/>
		<system-out>CMake Error at check_snapshot.cmake:15 (message):
  basin_beta20_unicycle: apfield simulate failed (exit 2)
</system-out>
	</testcase>
	<testcase name="snapshot_fig03_integrator_trajectory" classname="snapshot_fig03_integrator_trajectory" time="0.01" status="fail">
		<failure message=""/>
		<system-out></system-out>
	</testcase>
	<testcase name="snapshot_fig05_unicycle_trajectory" classname="snapshot_fig05_unicycle_trajectory" time="0.01" status="fail">
		<failure message=""/>
		<system-out></system-out>
	</testcase>
	<testcase name="snapshot_fig09_unicycle_disc_trajectory" classname="snapshot_fig09_unicycle_disc_trajectory" time="0.01" status="fail">
		<failure message=""/>
		<system-out></system-out>
	</testcase>
	<testcase name="snapshot_surface_beta20" classname="snapshot_surface_beta20" time="0.01" status="fail">
		<failure message=""/>
		<system-out></system-out>
	</testcase>
	<testcase name="snapshot_sweep_q4_2_radius" classname="snapshot_sweep_q4_2_radius" time="0.01" status="run">
		<system-out></system-out>
	</testcase>
	<testcase name="workflows.install_validator" classname="workflows.install_validator" time="0.01" status="fail">
		<failure message="Timeout"/>
		<system-out></system-out>
	</testcase>
	<testcase name="workflows.validate" classname="workflows.validate" time="0.01" status="notrun">
		<skipped message="Fixture dependency failed"/>
		<system-out></system-out>
	</testcase>
	<testcase name="pdf_text_is_selectable" classname="pdf_text_is_selectable" time="0.01" status="notrun">
		<skipped message="SKIP_RETURN_CODE=77"/>
		<system-out></system-out>
	</testcase>
	<testcase name="core_has_no_fused_multiply_add" classname="core_has_no_fused_multiply_add" time="0.01" status="disabled">
		<system-out></system-out>
	</testcase>
</testsuite>
