// `capkit COMMAND --help`: every option of every command, with its units and default (the usage
// line and summary are in the table of commands.cpp). A command of that table without an entry
// here prints its usage only, and the test of the help fails.
#include <cstring>

#include "cli/command.hpp"

namespace capkit::cli {
namespace {

struct Help {
  const char* command;
  const char* options;
};

const Help kHelp[] = {
    {"analyse",
     "  --model FILE        a musculoskeletal model (.yaml, capkit-model/1) or a robot (.urdf); required\n"
     "  --posture NAME      a named posture of the model (default: the coordinates' defaults)\n"
     "  --q \"v1 v2 ...\"     the independent coordinates, rad (rotational) or m (translational), in model\n"
     "                      order; outside a coordinate's range it is refused (or clamped with a warning\n"
     "                      where the model marks the coordinate clamped)\n"
     "  --frame NAME        end-effector body, frame or marker (default: the model's end_effector)\n"
     "  --task-axes x,y,z   ground axes of the task space (default: every axis the hand moves along)\n"
     "  --base LINK         robots: the chain's base link (default: the URDF's root)\n"
     "  --tip LINK          robots: the chain's tip link (default: the only leaf below the base)\n"
     "  --tool \"x y z\"      robots: the tool point in the tip link frame, m (default 0 0 0)\n"
     "  --horizon T         robots: the reachable space's time horizon, s > 0 (default 0.2)\n"
     "  --svg FILE.svg|off  the picture: the arm and its force polytope and ellipsoid at the hand in\n"
     "                      front, side and top views (default DIR/picture.svg; off: none)\n"
     "  --svg-scale S       the picture's scale, N per m > 0 (default: a round number that fits)\n"
     "  --meshes DIR2       also write every 3-D polytope as a triangle mesh DIR2/<set>.<ext>\n"
     "  --mesh-format F     obj, stl or ply (default obj; needs --meshes)\n"
     "  --out DIR           writes DIR/result.json (capkit-analysis/1); required\n"},
    {"cases",
     "  DIR...              directories of capkit-case/1 files (DIR/*.json, DIR/*/*.json)\n"
     "  --json              print the table as JSON\n"
     "  --repeat N          timed solves per instance after one warm-up, N >= 1 (default 5)\n"},
    {"compare",
     "  --human MODEL.yaml          the human musculoskeletal model; required\n"
     "  --posture NAME              a named posture of the human model (default: the defaults)\n"
     "  --q \"v1 ...\"                the human's independent coordinates, rad or m (range-checked)\n"
     "  --frame NAME                the human's end-effector frame (default: the model's end_effector)\n"
     "  --human-rotation \"9 numbers\" human ground frame -> task frame, row by row (default identity)\n"
     "  --robot ROBOT.urdf          the robot; required\n"
     "  --robot-q \"v1 ...\"          the robot's joint positions, rad or m (default: its default posture)\n"
     "  --base LINK --tip LINK      the robot's chain (defaults: the root, the only leaf)\n"
     "  --tool \"x y z\"              the robot's tool point in the tip link frame, m\n"
     "  --robot-rotation \"9 numbers\" robot base frame -> task frame, row by row (default identity)\n"
     "  --force \"fx fy fz\"          a required task force, N, in the task frame (repeatable)\n"
     "  --tolerance N               the human force polytope's ICHM tolerance, N > 0 (default 1)\n"
     "  --gravity on|off            bias both arms by their gravity torques (default on)\n"
     "  --svg FILE.svg|off          the picture: both arms and the three force polytopes in the task\n"
     "                              frame, front, side and top views (default DIR/picture.svg)\n"
     "  --svg-scale S               the picture's scale, N per m > 0 (default: a round number)\n"
     "  --meshes DIR2               also write the three force polytopes as meshes in DIR2\n"
     "  --mesh-format F             obj, stl or ply (default obj; needs --meshes)\n"
     "  --out DIR                   writes DIR/result.json (capkit-comparison/1); required\n"},
    {"inverse-dynamics",
     "  --model FILE        a musculoskeletal model (.yaml, or .osim); required\n"
     "  --motion FILE       the motion: an OpenSim .mot or .sto table, columns by coordinate name or\n"
     "                      4.x state path (/jointset/J/C/value); degrees when its header says\n"
     "                      inDegrees=yes; missing coordinates at their default (with a warning); required\n"
     "  --lowpass HZ        low-pass filter the coordinates first, cut-off in Hz > 0 (OpenSim's zero-lag\n"
     "                      3rd-order Butterworth after its padding; default: no filter)\n"
     "  --out DIR           writes DIR/<model>_InverseDynamics.sto: <coordinate>_moment (N m) or\n"
     "                      _force (N) per independent coordinate, one row per frame; required\n"},
    {"muscle-analysis",
     "  --model FILE        a musculoskeletal model (.yaml, or .osim); required\n"
     "  --motion FILE       the motion: an OpenSim .mot or .sto table, columns by coordinate name or\n"
     "                      4.x state path (/jointset/J/C/value); degrees when its header says\n"
     "                      inDegrees=yes; missing coordinates at their default (with a warning); required\n"
     "  --out DIR           writes DIR/<model>_Length.sto and DIR/<model>_MomentArm_<coordinate>.sto for\n"
     "                      every independent coordinate a muscle crosses (one column per muscle, m);\n"
     "                      required\n"},
    {"plot",
     "  SWEEP.csv           a CSV table with a header line (capkit sweep's output); first\n"
     "  --x COLUMN          the column along the horizontal axis (numbers); required\n"
     "  --y COLUMN          the column along the vertical axis (numbers); required\n"
     "  --value COLUMN      the column coloured (numbers; empty or nan: a grey cell); required\n"
     "  --out FILE.svg      the heat map with its colour bar; units from the column names\n"
     "                      (force_max_+x_N: N; docs/pictures.md); required\n"
     "  --title TEXT        the title (default: the value's name over the two others)\n"},
    {"solve",
     "  FILE.json           one capkit-case/1 problem\n"
     "  --out RESULT.json   write the result there (default: stdout)\n"},
    {"static-optimization",
     "  --model FILE        a musculoskeletal model (.yaml, or .osim); required\n"
     "  --motion FILE       the motion: an OpenSim .mot or .sto table, columns by coordinate name or\n"
     "                      4.x state path (/jointset/J/C/value); degrees when its header says\n"
     "                      inDegrees=yes; missing coordinates at their default (with a warning); required\n"
     "  --lowpass HZ        low-pass filter the coordinates first, Hz > 0 (as inverse-dynamics)\n"
     "  --exponent P        minimise the sum of activations to the power P >= 1 (default 2)\n"
     "  --passive-forces include|exclude\n"
     "                      whether the muscles' passive forces act in the torque balance (default\n"
     "                      include; exclude is OpenSim's StaticOptimization, whose results it matches)\n"
     "  --out DIR           writes DIR/<model>_StaticOptimization_force.sto (N) and _activation.sto, one\n"
     "                      column per muscle; an infeasible frame is reported on stderr and its row is\n"
     "                      nan; required\n"},
    {"sweep",
     "  --model FILE        the musculoskeletal model (.yaml, or OpenSim .osim); required\n"
     "  --postures FILE     the postures: .csv (a header 'name' or 'time' (s), then coordinate names;\n"
     "                      one posture per line; docs/studies.md) or an OpenSim motion .mot/.sto\n"
     "                      (one posture per time; its inDegrees says the unit); required\n"
     "  --out FILE.csv      the rows, one per posture in the file's order; its manifest FILE.csv.json\n"
     "                      beside it; required\n"
     "  --metrics LIST      sets, comma-separated: force (N), velocity (m/s), acceleration (m/s^2)\n"
     "                      (default force: with gravity)\n"
     "  --tolerance T       the ICHM tolerance: a number (force, N) or force=N,velocity=M_S,\n"
     "                      acceleration=M_S2 (defaults 1 N, 0.01 m/s, 0.1 m/s^2)\n"
     "  --threads N         workers, N >= 1 (default 1); the output is the same bytes for any N\n"
     "  --resume            continue FILE.csv after an interruption (kill -9 included); refused when\n"
     "                      it was computed with other inputs or options\n"
     "  --shard K/N         only every N-th posture from the K-th (K = 0 ... N-1); join the shards\n"
     "                      with capkit sweep-merge\n"
     "  --frame NAME        end-effector body, frame or marker (default: the model's end_effector)\n"
     "  --task-axes x,y,z   ground axes of the task space (default: every axis the hand moves along\n"
     "                      at the model's default posture)\n"
     "  --gravity on|off    bias the force and acceleration sets by the gravity torques (default on)\n"
     "  --q-units rad|deg   unit of the rotational coordinates in a .csv posture file (default rad;\n"
     "                      translational ones are in m)\n"},
    {"validate",
     "  --model FILE.yaml       the musculoskeletal model; required\n"
     "  --postures FILE         postures to check: the posture CSV of capkit sweep (rad or m), or a\n"
     "                          motion (.mot, .sto: one posture per frame)\n"
     "  --posture NAME          a named posture to check (repeatable); without these two: every\n"
     "                          named posture of the model\n"
     "  --frame NAME            end-effector body, frame or marker (default: the model's end_effector)\n"
     "  --task-axes x,y,z       the sets' task axes (default: every axis the hand moves along)\n"
     "  --support-directions N  Ipopt support checks: N random directions (seed 1) and up to N facet\n"
     "                          normals per polytope, 1 <= N <= 10000 (default 24)\n"
     "  --opensim-results DIR   also check OpenSim's static-optimisation forces x our moment arms\n"
     "                          against its inverse-dynamics moments along the --postures motion, per\n"
     "                          coordinate: max difference <= 2 % of the peak moment. DIR holds\n"
     "                          <model>_StaticOptimization_force.sto (N) and <model>_InverseDynamics.sto\n"
     "                          (N m or N)\n"
     "  --opensim-forces FILE   the force file by name (relative: inside DIR)\n"
     "  --opensim-inverse-dynamics FILE  the inverse-dynamics file by name (relative: inside DIR)\n"
     "  --lowpass HZ            low-pass filter the motion first, as OpenSim's tools did (Hz; arm26: 6)\n"
     "  --out DIR               writes DIR/report.json, DIR/report.md and DIR/<posture>.svg; the exit\n"
     "                          code is 1 when a check fails (docs/model-validation.md); required\n"},
    {"sweep-merge",
     "  OUT.csv             the joined output (and OUT.csv.json), the same bytes as one machine's run\n"
     "  SHARD.csv...        every shard of one sweep (--shard K/N, K = 0 ... N-1), each complete\n"},
};

}  // namespace

const char* command_help(const std::string& command) {
  for (const Help& h : kHelp)
    if (command == h.command) return h.options;
  return nullptr;
}

}  // namespace capkit::cli
