# The spatial showcase (issue 13, docs/spatial.md): a spatial four-bar (RSUR) with its coupler
# meshed as a solid (10-node tetrahedra) and its follower as 3D beams, gravity, 1200 rpm, modal
# damping, through the general case set (12 rigid + 9 per mode). Included by Makefile.pipeline,
# which gives BUILD, BIN, FEA, SIM, RECOVER, RUNS, PY and QUIET.
#
#   make -f Makefile.pipeline spatial             MAM, MDM, QSR, hot spots, field, plots, table, and
#                                                 the same-mesh many-mode reference
#   make -f Makefile.pipeline spatial-reference   also the fine-mesh, many-mode reference (docs/spatial.md)
#
# Sizes are variables, so the test runs the same rules smaller (tests/spatial/pipeline_test.sh).
SPATIAL_DIR ?= $(RUNS)/spatial
# SPATIAL_H: the coupler's mesh size in the shank, m (h / 3 on the bores); SPATIAL_OUTPUTS: output
# steps per crank cycle. The tables and plots are of the last crank cycle.
SPATIAL_H ?= 0.003
SPATIAL_CYCLES ?= 5
SPATIAL_OUTPUTS ?= 360
SPATIAL_COUPLER_MODES ?= 6
SPATIAL_FOLLOWER_MODES ?= 6
SPATIAL_HOTSPOTS ?= 3
# The references: the same meshes with many modes (the methods' truncation error), and a finer
# coupler mesh and twice the follower's elements with many modes (the converged answer).
SPATIAL_MODES_REF_COUPLER ?= 16
SPATIAL_MODES_REF_FOLLOWER ?= 8
SPATIAL_REF_H ?= 0.002
SPATIAL_REF_COUPLER_MODES ?= 16
SPATIAL_REF_FOLLOWER_MODES ?= 8

SPATIAL_SRC := pipelines/spatial
SPATIAL_SCENE := $(SPATIAL_SRC)/scene.toml
SPATIAL_POINTS := $(SPATIAL_SRC)/points.toml
SPATIAL_SCENE_SET := --set time.t_end_cycles=$(SPATIAL_CYCLES) --set time.outputs_per_cycle=$(SPATIAL_OUTPUTS)
SPATIAL_RIGID_SET := --set bodies.coupler.type=rigid --set bodies.follower.type=rigid
SPATIAL_MESH_SET = --set mesh.file=$(abspath $(@D))/coupler.msh

.PHONY: spatial spatial-reference

spatial: $(SPATIAL_DIR)/summary.txt $(SPATIAL_DIR)/stress.png $(SPATIAL_DIR)/spatial.png
	@cat $(SPATIAL_DIR)/summary.txt

spatial-reference: $(SPATIAL_DIR)/summary_reference.txt $(SPATIAL_DIR)/spatial_reference.png
	@cat $(SPATIAL_DIR)/summary_reference.txt

# --- meshes, modes and influence: main/ (the model), modes_ref/ (same meshes, many modes),
# reference/ (finer meshes, many modes). One fea run writes both files of a body (grouped targets,
# &:, GNU make 4.3 as in Debian 12).
$(SPATIAL_DIR)/main/coupler.msh: $(SPATIAL_SRC)/coupler.geo
	@mkdir -p $(@D)
	gmsh -3 -order 2 -setnumber h $(SPATIAL_H) $< -format msh41 -o $@ > $(@D)/gmsh.log || (cat $(@D)/gmsh.log; false)

$(SPATIAL_DIR)/reference/coupler.msh: $(SPATIAL_SRC)/coupler.geo
	@mkdir -p $(@D)
	gmsh -3 -order 2 -setnumber h $(SPATIAL_REF_H) $< -format msh41 -o $@ > $(@D)/gmsh.log || (cat $(@D)/gmsh.log; false)

$(SPATIAL_DIR)/main/coupler_modes.h5 $(SPATIAL_DIR)/main/coupler_influence.h5 &: $(SPATIAL_SRC)/coupler.toml $(SPATIAL_DIR)/main/coupler.msh $(FEA)
	$(FEA) modes --model $< $(SPATIAL_MESH_SET) -o $(@D)/coupler_modes.h5 --influence $(@D)/coupler_influence.h5 $(QUIET)

$(SPATIAL_DIR)/modes_ref/coupler_modes.h5 $(SPATIAL_DIR)/modes_ref/coupler_influence.h5 &: $(SPATIAL_SRC)/coupler.toml $(SPATIAL_DIR)/main/coupler.msh $(FEA)
	@mkdir -p $(@D)
	$(FEA) modes --model $< --set mesh.file=$(abspath $(SPATIAL_DIR))/main/coupler.msh --set modes.count=$(SPATIAL_MODES_REF_COUPLER) -o $(@D)/coupler_modes.h5 \
	  --influence $(@D)/coupler_influence.h5 $(QUIET)

$(SPATIAL_DIR)/reference/coupler_modes.h5 $(SPATIAL_DIR)/reference/coupler_influence.h5 &: $(SPATIAL_SRC)/coupler.toml $(SPATIAL_DIR)/reference/coupler.msh $(FEA)
	$(FEA) modes --model $< $(SPATIAL_MESH_SET) --set modes.count=$(SPATIAL_REF_COUPLER_MODES) -o $(@D)/coupler_modes.h5 \
	  --influence $(@D)/coupler_influence.h5 $(QUIET)

$(SPATIAL_DIR)/main/follower_modes.h5 $(SPATIAL_DIR)/main/follower_influence.h5 &: $(SPATIAL_SRC)/follower.toml $(FEA)
	@mkdir -p $(@D)
	$(FEA) modes --model $< -o $(@D)/follower_modes.h5 --influence $(@D)/follower_influence.h5 $(QUIET)

$(SPATIAL_DIR)/modes_ref/follower_modes.h5 $(SPATIAL_DIR)/modes_ref/follower_influence.h5 &: $(SPATIAL_SRC)/follower.toml $(FEA)
	@mkdir -p $(@D)
	$(FEA) modes --model $< --set modes.count=$(SPATIAL_MODES_REF_FOLLOWER) -o $(@D)/follower_modes.h5 --influence $(@D)/follower_influence.h5 $(QUIET)

# The follower at 24 elements: the tip (joint C2) moves from node 13 to node 25.
SPATIAL_REF_FOLLOWER_SET := --set mesh.line.elements=24 --set supports.2.node=25 --set 'influence.load_nodes=[1, 25]'
$(SPATIAL_DIR)/reference/follower_modes.h5 $(SPATIAL_DIR)/reference/follower_influence.h5 &: $(SPATIAL_SRC)/follower.toml $(FEA)
	@mkdir -p $(@D)
	$(FEA) modes --model $< $(SPATIAL_REF_FOLLOWER_SET) --set modes.count=$(SPATIAL_REF_FOLLOWER_MODES) -o $(@D)/follower_modes.h5 \
	  --influence $(@D)/follower_influence.h5 $(QUIET)

SPATIAL_MODES_ARGS = --modes coupler=$(@D)/coupler_modes.h5 --modes follower=$(@D)/follower_modes.h5
SPATIAL_INFLUENCE = $(SPATIAL_DIR)/$(1)/coupler_influence.h5 $(SPATIAL_DIR)/$(1)/follower_influence.h5

# --- trajectories: flexible links (main), rigid links (QSR), the two references
$(SPATIAL_DIR)/main/trajectory.h5: $(SPATIAL_SCENE) $(SPATIAL_DIR)/main/coupler_modes.h5 $(SPATIAL_DIR)/main/follower_modes.h5 $(SIM)
	$(SIM) --scene $< $(SPATIAL_SCENE_SET) --set bodies.coupler.modes_used=$(SPATIAL_COUPLER_MODES) \
	  --set bodies.follower.modes_used=$(SPATIAL_FOLLOWER_MODES) $(SPATIAL_MODES_ARGS) -o $@ $(QUIET)

$(SPATIAL_DIR)/main/trajectory_rigid.h5: $(SPATIAL_SCENE) $(SPATIAL_DIR)/main/coupler_modes.h5 $(SPATIAL_DIR)/main/follower_modes.h5 $(SIM)
	$(SIM) --scene $< $(SPATIAL_SCENE_SET) $(SPATIAL_RIGID_SET) $(SPATIAL_MODES_ARGS) -o $@ $(QUIET)

$(SPATIAL_DIR)/modes_ref/trajectory.h5: $(SPATIAL_SCENE) $(SPATIAL_DIR)/modes_ref/coupler_modes.h5 $(SPATIAL_DIR)/modes_ref/follower_modes.h5 $(SIM)
	$(SIM) --scene $< $(SPATIAL_SCENE_SET) --set bodies.coupler.modes_used=$(SPATIAL_MODES_REF_COUPLER) \
	  --set bodies.follower.modes_used=$(SPATIAL_MODES_REF_FOLLOWER) $(SPATIAL_MODES_ARGS) -o $@ $(QUIET)

$(SPATIAL_DIR)/reference/trajectory.h5: $(SPATIAL_SCENE) $(SPATIAL_DIR)/reference/coupler_modes.h5 $(SPATIAL_DIR)/reference/follower_modes.h5 $(SIM)
	$(SIM) --scene $< $(SPATIAL_SCENE_SET) --set joints.C2.node2=25 --set bodies.coupler.modes_used=$(SPATIAL_REF_COUPLER_MODES) \
	  --set bodies.follower.modes_used=$(SPATIAL_REF_FOLLOWER_MODES) $(SPATIAL_MODES_ARGS) -o $@ $(QUIET)

# The geometrically exact follower (docs/spatial.md §5): the same scene with the follower as a
# spatial nodal beam of its body model's 12 elements (co-rotational, docs/nodal-beams.md §1.1) and
# the coupler as in the main run.
SPATIAL_NODAL_SET := --set bodies.follower.type=nodal_beam --set bodies.follower.model=follower.toml
$(SPATIAL_DIR)/nodal/trajectory.h5: $(SPATIAL_SCENE) $(SPATIAL_DIR)/main/coupler_modes.h5 $(SIM)
	@mkdir -p $(@D)
	$(SIM) --scene $< $(SPATIAL_SCENE_SET) --set bodies.coupler.modes_used=$(SPATIAL_COUPLER_MODES) $(SPATIAL_NODAL_SET) \
	  --modes coupler=$(SPATIAL_DIR)/main/coupler_modes.h5 -o $@ $(QUIET)

# --- recovery. The main run: MAM and MDM at the points and the hot spots of the von Mises scan,
# the von Mises field over the last crank cycle for ParaView (every 2nd step), and the histories
# plot. The hot spots then become fixed points (hotspot_points.py) for QSR and the references.
$(SPATIAL_DIR)/stress.h5: $(SPATIAL_DIR)/main/trajectory.h5 $(call SPATIAL_INFLUENCE,main) $(SPATIAL_POINTS) $(RECOVER)
	$(RECOVER) --trajectory $< $(foreach f,$(call SPATIAL_INFLUENCE,main),--influence $(f)) --points $(SPATIAL_POINTS) \
	  --hotspots $(SPATIAL_HOTSPOTS) --criterion vonmises -o $@ --csv $(SPATIAL_DIR)/stress.csv $(QUIET)

# The field of the last crank cycle, every output step: recover on the trajectory cut to that cycle
# (last_cycle.py); the von Mises criterion, as the scan.
$(SPATIAL_DIR)/main/trajectory_last_cycle.h5: $(SPATIAL_DIR)/main/trajectory.h5 $(SPATIAL_SRC)/last_cycle.py
	$(PY) $(SPATIAL_SRC)/last_cycle.py $< $(SPATIAL_OUTPUTS) -o $@

$(SPATIAL_DIR)/field.xdmf: $(SPATIAL_DIR)/main/trajectory_last_cycle.h5 $(call SPATIAL_INFLUENCE,main) $(RECOVER)
	$(RECOVER) --trajectory $< --influence $(SPATIAL_DIR)/main/coupler_influence.h5 --hotspots 1 --criterion vonmises \
	  --field $@ --field-every 1 --methods mam -o $(SPATIAL_DIR)/field_stress.h5 $(QUIET)

# The hot spots as fixed points (node ids on the main mesh; for the fine-mesh reference the nearest
# node of its mesh and the refined follower's elements).
$(SPATIAL_DIR)/points_all.toml: $(SPATIAL_DIR)/stress.h5 $(SPATIAL_POINTS) $(SPATIAL_SRC)/hotspot_points.py
	$(PY) $(SPATIAL_SRC)/hotspot_points.py $< $(SPATIAL_POINTS) -o $@

$(SPATIAL_DIR)/points_reference.toml: $(SPATIAL_DIR)/stress.h5 $(SPATIAL_POINTS) $(SPATIAL_DIR)/reference/coupler_influence.h5 \
                                      $(SPATIAL_SRC)/hotspot_points.py
	$(PY) $(SPATIAL_SRC)/hotspot_points.py $< $(SPATIAL_POINTS) --nearest-node coupler=$(SPATIAL_DIR)/reference/coupler_influence.h5 \
	  --refine follower=2 -o $@

$(SPATIAL_DIR)/stress_qsr.h5: $(SPATIAL_DIR)/main/trajectory_rigid.h5 $(call SPATIAL_INFLUENCE,main) $(SPATIAL_DIR)/points_all.toml $(RECOVER)
	$(RECOVER) --trajectory $< $(foreach f,$(call SPATIAL_INFLUENCE,main),--influence $(f)) \
	  --points $(SPATIAL_DIR)/points_all.toml --methods mam -o $@ --csv $(SPATIAL_DIR)/stress_qsr.csv $(QUIET)

$(SPATIAL_DIR)/stress_modes_ref.h5: $(SPATIAL_DIR)/modes_ref/trajectory.h5 $(call SPATIAL_INFLUENCE,modes_ref) $(SPATIAL_DIR)/points_all.toml $(RECOVER)
	$(RECOVER) --trajectory $< $(foreach f,$(call SPATIAL_INFLUENCE,modes_ref),--influence $(f)) \
	  --points $(SPATIAL_DIR)/points_all.toml --methods mam,mdm -o $@ $(QUIET)

# The nodal follower's stresses at the follower's points and hot spots (method nodal).
$(SPATIAL_DIR)/points_follower.toml: $(SPATIAL_DIR)/points_all.toml $(SPATIAL_SRC)/body_points.py
	$(PY) $(SPATIAL_SRC)/body_points.py $< follower -o $@

$(SPATIAL_DIR)/stress_nodal.h5: $(SPATIAL_DIR)/nodal/trajectory.h5 $(SPATIAL_DIR)/points_follower.toml $(RECOVER)
	$(RECOVER) --trajectory $< --points $(SPATIAL_DIR)/points_follower.toml -o $@ $(QUIET)

# The fine-mesh reference: the follower's midspan is element 12 of 24.
SPATIAL_REF_POINTS_SET := --set points.follower_mid.element=12 --set points.follower_mid_z.element=12
$(SPATIAL_DIR)/stress_reference.h5: $(SPATIAL_DIR)/reference/trajectory.h5 $(call SPATIAL_INFLUENCE,reference) $(SPATIAL_DIR)/points_reference.toml $(RECOVER)
	$(RECOVER) --trajectory $< $(foreach f,$(call SPATIAL_INFLUENCE,reference),--influence $(f)) \
	  --points $(SPATIAL_DIR)/points_reference.toml $(SPATIAL_REF_POINTS_SET) --methods mam,mdm -o $@ $(QUIET)

# --- table and plots
SPATIAL_TITLE = spatial four-bar (RSUR), 1200 rpm, solid coupler and beam follower, last crank cycle
$(SPATIAL_DIR)/summary.txt: $(SPATIAL_DIR)/stress.h5 $(SPATIAL_DIR)/stress_qsr.h5 $(SPATIAL_DIR)/stress_modes_ref.h5 \
                            $(SPATIAL_DIR)/stress_nodal.h5 $(SPATIAL_DIR)/field.xdmf $(SPATIAL_SRC)/summary.py
	$(PY) $(SPATIAL_SRC)/summary.py --main $< --qsr $(SPATIAL_DIR)/stress_qsr.h5 --cycle-steps $(SPATIAL_OUTPUTS) \
	  --reference "same meshes, $(SPATIAL_MODES_REF_COUPLER) + $(SPATIAL_MODES_REF_FOLLOWER) modes=$(SPATIAL_DIR)/stress_modes_ref.h5" \
	  --reference "geometrically exact follower (spatial nodal beam, same 12 elements)=$(SPATIAL_DIR)/stress_nodal.h5" > $@

$(SPATIAL_DIR)/spatial.png: $(SPATIAL_DIR)/stress.h5 $(SPATIAL_DIR)/stress_qsr.h5 $(SPATIAL_DIR)/stress_modes_ref.h5 $(SPATIAL_SRC)/summary.py
	$(PY) $(SPATIAL_SRC)/summary.py --main $< --qsr $(SPATIAL_DIR)/stress_qsr.h5 --cycle-steps $(SPATIAL_OUTPUTS) \
	  --reference "$(SPATIAL_MODES_REF_COUPLER) + $(SPATIAL_MODES_REF_FOLLOWER) modes=$(SPATIAL_DIR)/stress_modes_ref.h5" \
	  --plot $@ --title "$(SPATIAL_TITLE)" > /dev/null

$(SPATIAL_DIR)/stress.png: $(SPATIAL_DIR)/stress.h5 scripts/plot_stress.py
	$(PY) scripts/plot_stress.py $< -o $@ --points hot_coupler_1,coupler_mid_y,coupler_near_B,hot_follower_1 \
	  --title "spatial four-bar, whole run (start-up transient, then steady)"

$(SPATIAL_DIR)/summary_reference.txt: $(SPATIAL_DIR)/stress.h5 $(SPATIAL_DIR)/stress_qsr.h5 $(SPATIAL_DIR)/stress_modes_ref.h5 \
                                      $(SPATIAL_DIR)/stress_reference.h5 $(SPATIAL_SRC)/summary.py
	$(PY) $(SPATIAL_SRC)/summary.py --main $< --qsr $(SPATIAL_DIR)/stress_qsr.h5 --cycle-steps $(SPATIAL_OUTPUTS) \
	  --reference "same meshes, $(SPATIAL_MODES_REF_COUPLER) + $(SPATIAL_MODES_REF_FOLLOWER) modes=$(SPATIAL_DIR)/stress_modes_ref.h5" \
	  --reference "fine meshes (h = $(SPATIAL_REF_H) m, 24 beams), $(SPATIAL_REF_COUPLER_MODES) + $(SPATIAL_REF_FOLLOWER_MODES) modes=$(SPATIAL_DIR)/stress_reference.h5" > $@

$(SPATIAL_DIR)/spatial_reference.png: $(SPATIAL_DIR)/stress.h5 $(SPATIAL_DIR)/stress_qsr.h5 $(SPATIAL_DIR)/stress_reference.h5 $(SPATIAL_SRC)/summary.py
	$(PY) $(SPATIAL_SRC)/summary.py --main $< --qsr $(SPATIAL_DIR)/stress_qsr.h5 --cycle-steps $(SPATIAL_OUTPUTS) \
	  --reference "reference=$(SPATIAL_DIR)/stress_reference.h5" --plot $@ --title "$(SPATIAL_TITLE)" > /dev/null
