// Scenario I/O arrives with issue 3.
