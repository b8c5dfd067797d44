# Deployment files (deploy/): validated without a Docker engine or a cluster, with docker-compose
# and kubectl, against the built programs, and the evosun entrypoint run with a stand-in and the
# real evosun.
isee_add_test(test_deploy LABELS "deploy"
  SOURCES shell.cpp deploy_model.cpp daemon_cli.cpp dockerfile.cpp
          render_test.cpp command_line_test.cpp consistency_test.cpp entrypoint_test.cpp
          runtime_packages_test.cpp
  LIBS yaml-cpp)
add_dependencies(test_deploy evosun hinton yars)
