<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="(empty)"
	tests="3"
	failures="0"
	disabled="0"
	skipped="0"
	hostname=""
	time="1"
	timestamp="2026-12-22T04:00:00"
	>
	<testcase name="layering" classname="layering" time="0.01" status="run">
		<system-out></system-out>
	</testcase>
	<testcase name="snapshot_fig05_unicycle_trajectory" classname="snapshot_fig05_unicycle_trajectory" time="0.01" status="run">
		<system-out></system-out>
	</testcase>
	<testcase name="snapshot_surface_beta20" classname="snapshot_surface_beta20" time="0.01" status="run">
		<system-out></system-out>
	</testcase>
</testsuite>
