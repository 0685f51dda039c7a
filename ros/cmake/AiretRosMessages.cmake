# Message generation for a ROS 1 interface package with Debian's generators, without catkin:
# genaction (actionlib_msgs) turns .action files into messages at configure time, gencpp writes
# the C++ headers and genpy the Python modules at build time. The result is a package laid out
# as a catkin devel space under AIRET_ROS_PREFIX (build/ros):
#   share/<pkg>/{package.xml,msg,srv,action}   found through ROS_PACKAGE_PATH (rosmsg, rossrv)
#   include/<pkg>/*.h                          C++ (target <pkg>_cpp, an INTERFACE library)
#   lib/python3/dist-packages/<pkg>/{msg,srv}  Python (rosservice, rostopic, rospy)

# The Python that has Debian's genmsg, gencpp and genpy (a pyenv or venv python3 on PATH has not).
function(airet_ros_find_python out)
  foreach(candidate /usr/bin/python3 python3)
    find_program(_py NAMES ${candidate} NO_CACHE)
    if(_py)
      execute_process(COMMAND ${_py} -c "import genmsg, gencpp, genpy"
                      RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(${out} ${_py} PARENT_SCOPE)
        return()
      endif()
    endif()
    unset(_py)
  endforeach()
  set(${out} "" PARENT_SCOPE)
endfunction()

# airet_ros_generate_messages(PACKAGE name SOURCE_DIR dir DEPENDS pkg... PYTHON python)
function(airet_ros_generate_messages)
  cmake_parse_arguments(ARG "" "PACKAGE;SOURCE_DIR;PYTHON" "DEPENDS" ${ARGN})
  set(pkg ${ARG_PACKAGE})
  set(share ${AIRET_ROS_PREFIX}/share/${pkg})
  set(cpp_out ${AIRET_ROS_PREFIX}/include/${pkg})
  set(py_out ${AIRET_ROS_PREFIX}/lib/python3/dist-packages/${pkg})
  file(MAKE_DIRECTORY ${share}/msg ${share}/srv ${share}/action ${cpp_out} ${py_out}/msg
       ${py_out}/srv)
  configure_file(${ARG_SOURCE_DIR}/package.xml ${share}/package.xml COPYONLY)

  # Search path of every package the messages refer to (pkg:dir as genmsg wants it).
  set(include_flags -I${pkg}:${share}/msg)
  foreach(dep IN LISTS ARG_DEPENDS)
    find_path(_dep_msg_dir NAMES package.xml PATHS /usr/share/${dep} ${CMAKE_PREFIX_PATH}
              PATH_SUFFIXES share/${dep} NO_CACHE NO_DEFAULT_PATH)
    if(NOT _dep_msg_dir OR NOT IS_DIRECTORY ${_dep_msg_dir}/msg)
      message(FATAL_ERROR "${pkg}: the message package ${dep} is not installed (share/${dep}/msg)")
    endif()
    list(APPEND include_flags -I${dep}:${_dep_msg_dir}/msg)
    unset(_dep_msg_dir)
  endforeach()

  # Sources are copied into the package (rosmsg reads them there); actions become seven messages.
  file(GLOB msgs CONFIGURE_DEPENDS ${ARG_SOURCE_DIR}/msg/*.msg)
  file(GLOB srvs CONFIGURE_DEPENDS ${ARG_SOURCE_DIR}/srv/*.srv)
  file(GLOB actions CONFIGURE_DEPENDS ${ARG_SOURCE_DIR}/action/*.action)
  set(all_msgs "")
  foreach(f IN LISTS msgs)
    get_filename_component(name ${f} NAME)
    configure_file(${f} ${share}/msg/${name} COPYONLY)
    list(APPEND all_msgs ${share}/msg/${name})
  endforeach()
  set(all_srvs "")
  foreach(f IN LISTS srvs)
    get_filename_component(name ${f} NAME)
    configure_file(${f} ${share}/srv/${name} COPYONLY)
    list(APPEND all_srvs ${share}/srv/${name})
  endforeach()
  foreach(f IN LISTS actions)
    get_filename_component(name ${f} NAME)
    get_filename_component(stem ${f} NAME_WE)
    configure_file(${f} ${share}/action/${name} COPYONLY)
    # Into a scratch folder first: copied only when changed, so a reconfigure rebuilds nothing.
    set(scratch ${CMAKE_CURRENT_BINARY_DIR}/genaction)
    execute_process(COMMAND ${ARG_PYTHON} /usr/lib/actionlib_msgs/genaction.py ${f} -o ${scratch}
                    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${pkg}: genaction failed on ${f}: ${err}")
    endif()
    foreach(part Action ActionGoal ActionResult ActionFeedback Goal Result Feedback)
      configure_file(${scratch}/${stem}${part}.msg ${share}/msg/${stem}${part}.msg COPYONLY)
      list(APPEND all_msgs ${share}/msg/${stem}${part}.msg)
    endforeach()
  endforeach()

  set(gencpp /usr/lib/gencpp/gen_cpp.py)
  set(genmsg_py /usr/lib/genpy/genmsg_py.py)
  set(gensrv_py /usr/lib/genpy/gensrv_py.py)
  set(outputs "")
  set(py_modules "")
  foreach(kind msg srv)
    if(kind STREQUAL "msg")
      set(files ${all_msgs})
      set(py_bin ${genmsg_py})
    else()
      set(files ${all_srvs})
      set(py_bin ${gensrv_py})
    endif()
    foreach(f IN LISTS files)
      get_filename_component(stem ${f} NAME_WE)
      # A message's header includes those of the messages it uses: every one is a dependency.
      add_custom_command(OUTPUT ${cpp_out}/${stem}.h
        COMMAND ${ARG_PYTHON} ${gencpp} ${f} ${include_flags} -p ${pkg} -o ${cpp_out}
                -e /usr/share/gencpp
        DEPENDS ${f} ${all_msgs} ${gencpp}
        COMMENT "gencpp ${pkg}/${stem}" VERBATIM)
      add_custom_command(OUTPUT ${py_out}/${kind}/_${stem}.py
        COMMAND ${ARG_PYTHON} ${py_bin} ${f} ${include_flags} -p ${pkg} -o ${py_out}/${kind}
        DEPENDS ${f} ${all_msgs} ${py_bin}
        COMMENT "genpy ${pkg}/${stem}" VERBATIM)
      list(APPEND outputs ${cpp_out}/${stem}.h)
      list(APPEND py_modules ${py_out}/${kind}/_${stem}.py)
    endforeach()
  endforeach()
  if(NOT EXISTS ${py_out}/__init__.py)
    file(WRITE ${py_out}/__init__.py "")
  endif()
  foreach(kind msg srv)
    add_custom_command(OUTPUT ${py_out}/${kind}/__init__.py
      COMMAND ${ARG_PYTHON} ${genmsg_py} -o ${py_out}/${kind} --initpy
      DEPENDS ${py_modules}
      COMMENT "genpy ${pkg}/${kind}/__init__.py" VERBATIM)
    list(APPEND py_modules ${py_out}/${kind}/__init__.py)
  endforeach()

  add_custom_target(${pkg}_generate ALL DEPENDS ${outputs} ${py_modules})
  add_library(${pkg}_cpp INTERFACE)
  target_include_directories(${pkg}_cpp SYSTEM INTERFACE ${AIRET_ROS_PREFIX}/include)
  add_dependencies(${pkg}_cpp ${pkg}_generate)
endfunction()
