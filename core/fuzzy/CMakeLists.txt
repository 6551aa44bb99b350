target_sources(
    slidingarm_core PRIVATE It2Set.cpp RuleBase.cpp SetPair.cpp TypeReducer.cpp FuzzyNominalModel.cpp)
