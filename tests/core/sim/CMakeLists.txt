# tests of core/sim
