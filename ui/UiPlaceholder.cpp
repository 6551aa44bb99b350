// The window arrives with issue 4.
