add_library(aquaCore
    atomicWrite.cpp
    progress.cpp
    dictionary.cpp
    dictionaryIO.cpp
    dimensionSet.cpp
    error.cpp
    token.cpp
    tokenizer.cpp
    argList.cpp
    time.cpp
    timeName.cpp
    timeSelector.cpp
)
target_include_directories(aquaCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(aquaCore PRIVATE AQUA_ETC_DIR="${AQUA_ETC_DIR}")
