# tests of core/dynamics
