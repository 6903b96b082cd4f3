<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="(empty)"
	tests="2"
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
	<testcase name="core_tests" classname="core_tests" time="0.01" status="run">
