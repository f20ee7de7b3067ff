# arena/io: strict JSON input and output, the configs and team setups read from it, SHA-256,
# PNG, HTML escaping and number text. Links only sim, stp and the libraries below.
arena_room(io
  SOURCES
    json_reader.cpp
    bounds.cpp
    replace_file.cpp
    json_writer.cpp
    json_spans.cpp
    line_limit.cpp
    number_format.cpp
    shell_word.cpp
    html_escape.cpp
    config_json.cpp
    team_config_json.cpp
    team_parameters.cpp
    team_setup.cpp
    perception_config.cpp
    sha256.cpp
    png_writer.cpp
  LINKS sim stp nlohmann_json::nlohmann_json)
target_link_libraries(arena_io PRIVATE OpenSSL::Crypto ZLIB::ZLIB)
