# cmake -DPREFIX=... -DSOURCE=... -DBUILD=... -P build_consumer.cmake: configure, build and run
# the consumer project against the installed Airet package; fails on any step.
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${BUILD})
step(${CMAKE_COMMAND} -S ${SOURCE} -B ${BUILD} -G ${GENERATOR} -DCMAKE_PREFIX_PATH=${PREFIX}
     -DCMAKE_BUILD_TYPE=Release "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}")
step(${CMAKE_COMMAND} --build ${BUILD})
step(${BUILD}/consumer)
if(NOT step_output MATCHES "PickVacBox")
  message(FATAL_ERROR "the consumer did not print the reasoner's answer:\n${step_output}")
endif()
step(${PREFIX}/bin/airet reason --kb ${PREFIX}/share/airet/ontology
     --kb ${PREFIX}/share/airet/worlds/airlab --robot Tiago2 --task pick --object CerealBox1)
# The RDF/XML copies are installed apart from the folders `--kb` reads, and their catalogs still
# resolve: the store's RDF/XML imports the TBox's from ontology/rdfxml/.
step(${PREFIX}/bin/airet reason --kb ${PREFIX}/share/airet/worlds/airlab/rdfxml
     --kb ${PREFIX}/share/airet/ontology/airet-constraints.ttl --robot Tiago2 --task pick
     --object CerealBox1)
if(NOT step_output MATCHES "PickVacBoxTiago2Left +PickVacBox +left +yes")
  message(FATAL_ERROR "the installed RDF/XML store did not give the reasoner's answer:\n${step_output}")
endif()
