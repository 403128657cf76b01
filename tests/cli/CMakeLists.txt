# CLI contract tests: see cli_tests.cmake
