# tests of core/fuzzy
