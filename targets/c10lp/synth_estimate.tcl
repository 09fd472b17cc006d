# SPDX-License-Identifier: MIT
# The Cyclone 10 LP synthesis estimate (yosys, not Quartus). edalize's yosys flow sources this file in its
# read_files step, before its template calls synth, so this synth replaces the one edalize wrote.
# yosys 0.70's synth_intel maps no block RAM for -family cyclone10lp, and for cycloneive (the Cyclone 10 LP's
# fabric) its M9K techmap stops on the apps' frame buffers ("brams_map_m9k.v: Can't find object for defparam
# INIT"). So the memories are matched to M9K blocks by yosys' own M9K rules and left as those cells, counted, not
# mapped to primitives (hence no final hierarchy check); the rest is synth_intel's own flow.
proc synth {top} {
    synth_intel -family cycloneive -iopads -top $top -run begin:map_bram
    memory_bram -rules +/intel/common/brams_m9k.txt
    synth_intel -family cycloneive -iopads -top $top -run map_ffram:check
}
