target_sources(slidingarm_core PRIVATE ClopperPearson.cpp ParetoFront.cpp Random.cpp Ranking.cpp SignedRank.cpp)
