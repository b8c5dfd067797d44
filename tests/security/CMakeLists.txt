# CURVE security: key files and allowlists, the ZAP handler, the secured farm and sim endpoints,
# message-size limits, and the command lines (isee keygen, daemon flags, a secured local farm).
isee_add_test(test_security LABELS "security"
  SOURCES key_files_test.cpp guard_test.cpp endpoints_test.cpp warn_limiter_test.cpp
  LIBS isee_security evosun_wire hinton_wire yars_wire)
isee_add_test(test_security_cli LABELS "security" SOURCES cli_test.cpp LIBS isee_security evosun_store)
add_dependencies(test_security_cli isee evosun hinton yars)
isee_add_test(test_security_farm LABELS "security;slow" SOURCES farm_run_test.cpp LIBS isee_security)
add_dependencies(test_security_farm isee evosun hinton yars)
