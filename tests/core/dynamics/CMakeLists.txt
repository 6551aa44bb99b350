# tests of core/dynamics
slidingarm_add_test(test_arm_model SOURCES test_arm_model.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_analytic_plant SOURCES test_analytic_plant.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_bullet_plant SOURCES test_bullet_plant.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_plant_params SOURCES test_plant_params.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_sin_cos SOURCES test_sin_cos.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_friction SOURCES test_friction.cpp LIBS slidingarm::core LABELS core)
