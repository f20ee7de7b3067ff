# arena/ssl: the SSL community's formats: the project's own .proto files of the published SSL
# vision and referee messages (generated to C++ at build time), the SSL log file, and the export
# of a match log to it (arena export-ssl).

# The generated messages, a library of their own: protoc runs at build time on the project's
# .proto files, and the generated code is not held to the project's warning flags (its headers
# come in as system headers).
set(ssl_protos ssl_vision_detection ssl_vision_geometry ssl_vision_wrapper ssl_gc_referee_message)
set(ssl_proto_dir ${CMAKE_CURRENT_SOURCE_DIR}/proto)
set(ssl_generated_dir ${CMAKE_CURRENT_BINARY_DIR}/proto)
file(MAKE_DIRECTORY ${ssl_generated_dir})
set(ssl_generated "")
foreach(name IN LISTS ssl_protos)
  list(APPEND ssl_generated ${ssl_generated_dir}/${name}.pb.cc ${ssl_generated_dir}/${name}.pb.h)
endforeach()
list(TRANSFORM ssl_protos PREPEND ${ssl_proto_dir}/ OUTPUT_VARIABLE ssl_proto_files)
list(TRANSFORM ssl_proto_files APPEND .proto)
add_custom_command(
  OUTPUT ${ssl_generated}
  COMMAND protobuf::protoc --proto_path=${ssl_proto_dir} --cpp_out=${ssl_generated_dir}
          ${ssl_proto_files}
  DEPENDS ${ssl_proto_files} protobuf::protoc
  COMMENT "Generating the SSL messages' C++ from arena/ssl/proto")
add_library(arena_ssl_proto STATIC ${ssl_generated})
target_include_directories(arena_ssl_proto SYSTEM PUBLIC ${ssl_generated_dir})
target_link_libraries(arena_ssl_proto PUBLIC protobuf::libprotobuf)
target_compile_options(arena_ssl_proto PRIVATE -w)

arena_room(ssl
  SOURCES
    ssl_log_file.cpp
    ssl_geometry.cpp
    ssl_detection.cpp
    ssl_referee.cpp
    ssl_export.cpp
  LINKS arena_log arena_ssl_proto)
target_link_libraries(arena_ssl PRIVATE ZLIB::ZLIB)
