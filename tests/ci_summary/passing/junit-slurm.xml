<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="(empty)"
	tests="1"
	failures="0"
	disabled="0"
	skipped="0"
	hostname=""
	time="1"
	timestamp="2026-12-22T04:00:00"
	>
	<testcase name="slurm.docs_examples" classname="slurm.docs_examples" time="0.01" status="run">
		<system-out></system-out>
	</testcase>
</testsuite>
