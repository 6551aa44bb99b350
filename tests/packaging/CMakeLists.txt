# tests of packaging/
