# tests of core/control
