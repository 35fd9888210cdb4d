# `make paper`: the paper of a results folder (by default the one `replan reproduce --quick`
# writes in the source tree), into that folder's paper.pdf.
set(REPLAN_PAPER_RESULTS "${PROJECT_SOURCE_DIR}/results/quick"
    CACHE PATH "The results folder `make paper` sets the paper around")
add_custom_target(paper COMMAND replan paper ${REPLAN_PAPER_RESULTS}
                  DEPENDS replan
                  COMMENT "Setting the paper of ${REPLAN_PAPER_RESULTS}"
                  VERBATIM)
