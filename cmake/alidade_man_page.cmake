# Writes the man page alidade.1 (section 1) from the program's own help:
# `alidade --help` as its description and exit status, then one section per
# sub-command with its --help. Run as
#   cmake -DALIDADE=path/to/alidade -DOUTPUT=alidade.1 -DVERSION=0.1.0 -P alidade_man_page.cmake

function(help_of output)
  execute_process(COMMAND ${ALIDADE} ${ARGN} --help OUTPUT_VARIABLE text RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${ALIDADE} ${ARGN} --help exited with status ${status}")
  endif()
  set(${output} "${text}" PARENT_SCOPE)
endfunction()

# Roff-escaped text in a no-fill block: backslashes as \e, lines that start
# with a dot or an apostrophe guarded by \&.
function(roff_block output text)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${output} ".nf\n${text}\n.fi\n" PARENT_SCOPE)
endfunction()

help_of(main_help)
# The sub-commands: the indented names under "Subcommands:" in the main help.
string(REGEX REPLACE ".*Subcommands:\n" "" commands_text "${main_help}")
string(REGEX REPLACE "\n\n.*" "" commands_text "${commands_text}")
string(REGEX MATCHALL "(^|\n)  [a-z]+ " command_lines "${commands_text}")
set(page ".TH ALIDADE 1 \"\" \"alidade ${VERSION}\" \"User Commands\"\n")
string(APPEND page ".SH NAME\nalidade \\- sparse least-squares adjustment for photogrammetry and geodesy\n")
string(APPEND page ".SH SYNOPSIS\n.B alidade\n\\fICOMMAND\\fR [\\fIARGUMENTS\\fR] [\\fIOPTIONS\\fR]\n")
roff_block(block "${main_help}")
string(APPEND page ".SH DESCRIPTION\n${block}.SH COMMANDS\n")
foreach(line IN LISTS command_lines)
  string(STRIP "${line}" command)
  help_of(command_help ${command})
  roff_block(block "${command_help}")
  string(APPEND page ".SS \"alidade ${command}\"\n${block}")
endforeach()
file(WRITE ${OUTPUT} "${page}")
