<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="(empty)"
	tests="3"
	failures="0"
	disabled="0"
	skipped="1"
	hostname=""
	time="1"
	timestamp="2026-12-22T04:00:00"
	>
	<testcase name="layering" classname="layering" time="0.01" status="run">
		<system-out></system-out>
	</testcase>
	<testcase name="fuzz.png_reader" classname="fuzz.png_reader" time="0.01" status="run">
		<system-out></system-out>
	</testcase>
	<testcase name="fuzz.scenario_reader" classname="fuzz.scenario_reader" time="0.01" status="notrun">
		<skipped message="SKIP_RETURN_CODE=77"/>
		<system-out></system-out>
	</testcase>
</testsuite>
