<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="Linux-c++"
	tests="2"
	failures="0"
	disabled="0"
	skipped="0"
	hostname=""
	time="5"
	timestamp="2026-12-22T05:40:00"
	>
	<testcase name="workflows.install_validator" classname="workflows.install_validator" time="0.40" status="run">
		<system-out>the workflow validator is installed</system-out>
	</testcase>
	<testcase name="workflows.validate" classname="workflows.validate" time="4.10" status="run">
		<system-out>5 files valid</system-out>
	</testcase>
</testsuite>
