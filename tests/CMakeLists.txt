# One folder per module (tests/<module>/<unit>_test.cpp), shared test code in support/, the
# furrow executable as a process in cli/.
add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(frontend)
add_subdirectory(vocab)
add_subdirectory(backend)
add_subdirectory(eval)
add_subdirectory(sim)
add_subdirectory(loop)
add_subdirectory(slam)
add_subdirectory(config)
add_subdirectory(datasets)
add_subdirectory(cli)
