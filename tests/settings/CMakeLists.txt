# Episode settings: one validation for every reader (YAML, in process, farm codec, sim codec,
# the simulator), proven field by field.
isee_add_test(test_settings LABELS settings SOURCES agreement_test.cpp
              LIBS evosun_config hinton_wire hinton_eval yars_wire yars_load)
