# The paper's illustrations (figs 1, 2, 3, 7, 12): off-screen OSMesa renders of our own outputs
# (`snapdisk render`), composed and labelled by gnuplot. Included by the Makefile.
RENDER = ./bin/snapdisk render

# -- fig 1 (fig:hysteresis_sketch): one cycle of the swimming framed disk, its loop and states --
$(DATA)/fig-1-swim.dat: $(DATA)/fig-1.h5 bin/snapdisk
	./bin/snapdisk export $< swim > $@.tmp && mv $@.tmp $@
$(DATA)/fig-1-snaps.dat: $(DATA)/fig-1.h5 bin/snapdisk
	./bin/snapdisk export $< snaps_cycle1 > $@.tmp && mv $@.tmp $@
$(DATA)/fig-1-states.tsv $(DATA)/fig-1-results.tsv &: figures/fig-1/states.sh $(DATA)/fig-1-swim.dat $(DATA)/fig-1-snaps.dat bin/snapdisk
	bash figures/fig-1/states.sh $(DATA)
	./bin/snapdisk results $(DATA)/fig-1.h5 | cat - $(DATA)/fig-1-loop.tsv.tmp > $(DATA)/fig-1-results.tsv.tmp
	rm $(DATA)/fig-1-loop.tsv.tmp
	mv $(DATA)/fig-1-states.tsv.tmp $(DATA)/fig-1-states.tsv
	mv $(DATA)/fig-1-results.tsv.tmp $(DATA)/fig-1-results.tsv
# one render per state, the row looked up in the states table
figures/fig-1/$(QUALITY)/fig-1-%.png: $(DATA)/fig-1.h5 $(DATA)/fig-1-states.tsv bin/snapdisk
	@mkdir -p $(@D)
	$(RENDER) $< -o $@ --frame --no-springs --size 640x400 --elev 16 --azim -60 --half-height 0.72 --centre 0,0,0.12 \
	  $$(awk -F'\t' -v s=$* '$$1 == s {print "--group", $$2, "--point", $$3}' $(DATA)/fig-1-states.tsv)
figures/fig-1/$(QUALITY)/fig-1.pdf figures/fig-1/$(QUALITY)/fig-1.png &: figures/fig-1/plot.gp figures/common.gp \
    $(DATA)/fig-1-swim.dat $(DATA)/fig-1-snaps.dat $(DATA)/fig-1-states.tsv $(foreach s,A B T C,figures/fig-1/$(QUALITY)/fig-1-$(s).png)
	gnuplot -e "data='$(DATA)'; img='figures/fig-1/$(QUALITY)'; out='figures/fig-1/$(QUALITY)/fig-1.tmp'; quality='$(QUALITY)'" figures/fig-1/plot.gp
	mv figures/fig-1/$(QUALITY)/fig-1.tmp.pdf figures/fig-1/$(QUALITY)/fig-1.pdf
	mv figures/fig-1/$(QUALITY)/fig-1.tmp.png figures/fig-1/$(QUALITY)/fig-1.png

# -- fig 2 (fig:swell_sketch): the swelling pattern on fig 4's mesh, alpha > 1 and alpha < 1 ------
# the two pieces at their own rest shapes (inner disk x alpha, annulus x 1/alpha), and the relaxed disk
FIG2_R := $(RENDER) $(DATA)/fig-4.h5 --fill regions --size 640x560
figures/fig-2/$(QUALITY)/fig-2-pieces-up.png: $(DATA)/fig-4.h5 bin/snapdisk
	@mkdir -p $(@D)
	$(FIG2_R) -o $@ --rest-pieces --alpha 1.1 --elev 90 --azim 0 --half-height 1.16
figures/fig-2/$(QUALITY)/fig-2-pieces-down.png: $(DATA)/fig-4.h5 bin/snapdisk
	@mkdir -p $(@D)
	$(FIG2_R) -o $@ --rest-pieces --alpha 0.9 --elev 90 --azim 0 --half-height 1.16
figures/fig-2/$(QUALITY)/fig-2-shape-up.png: $(DATA)/fig-4.h5 bin/snapdisk
	@mkdir -p $(@D)
	$(FIG2_R) -o $@ --group sweep_e_up --point -1 --elev 22 --azim -60 --half-height 0.9
figures/fig-2/$(QUALITY)/fig-2-shape-down.png: $(DATA)/fig-4.h5 bin/snapdisk
	@mkdir -p $(@D)
	$(FIG2_R) -o $@ --group sweep_h_down --point -1 --elev 22 --azim -60 --half-height 0.9

# -- fig 3 (fig:associated_area): the one-ring of a real interior vertex of fig 4's mesh ----------
figures/fig-3/$(QUALITY)/fig-3-ring.png $(DATA)/fig-3-labels.tsv &: $(DATA)/fig-4.h5 bin/snapdisk
	@mkdir -p figures/fig-3/$(QUALITY)
	$(RENDER) $< -o figures/fig-3/$(QUALITY)/fig-3-ring.png --one-ring 0.3,0.2 --elev 90 --azim 0 --half-height 0.24 --size 800x800 \
	  > $(DATA)/fig-3-labels.tsv.tmp && mv $(DATA)/fig-3-labels.tsv.tmp $(DATA)/fig-3-labels.tsv

# -- fig 7 (fig:frame_sketch): the framed disk of fig 8, from its own flat and domed shapes -------
FIG7_R := $(RENDER) $(DATA)/fig-8.h5 --no-springs --size 640x400 --elev 24 --azim -60 --half-height 0.72 --centre 0,0,0.1
figures/fig-7/$(QUALITY)/fig-7-disk.png: $(DATA)/fig-8.h5 bin/snapdisk
	@mkdir -p $(@D)
	$(FIG7_R) -o $@
figures/fig-7/$(QUALITY)/fig-7-frame.png: $(DATA)/fig-8.h5 bin/snapdisk
	@mkdir -p $(@D)
	$(FIG7_R) -o $@ --frame --no-mesh
figures/fig-7/$(QUALITY)/fig-7-framed.png: $(DATA)/fig-8.h5 bin/snapdisk
	@mkdir -p $(@D)
	$(FIG7_R) -o $@ --frame --group sweep_e_up --point 0
figures/fig-7/$(QUALITY)/fig-7-dome.png: $(DATA)/fig-8.h5 bin/snapdisk
	@mkdir -p $(@D)
	$(FIG7_R) -o $@ --frame --group sweep_e_up --point -1

# -- fig 12 (fig:9-bead-illustration): the framed disk's states (fig 1's run) over the 9-bead states --
figures/fig-12/$(QUALITY)/fig-12-b9-%.png: $(DATA)/fig-13.h5 bin/snapdisk
	@mkdir -p $(@D)
	$(RENDER) $< -o $@ --nine-bead $* --size 520x400 --elev 20 --azim -60 --half-height 0.75 --centre 0,0,0.3
figures/fig-12/$(QUALITY)/fig-12-side-%.png: $(DATA)/fig-13.h5 bin/snapdisk
	@mkdir -p $(@D)
	$(RENDER) $< -o $@ --nine-bead $* --size 520x300 --elev 0 --azim -75 --half-height 0.7 --centre 0,0,0.5

# the composed figures: gnuplot sets the renders side by side with their labels
define render_figure
figures/fig-$(1)/$(QUALITY)/fig-$(1).pdf figures/fig-$(1)/$(QUALITY)/fig-$(1).png &: figures/fig-$(1)/plot.gp figures/common.gp $(2)
	gnuplot -e "data='$(DATA)'; img='figures/fig-$(1)/$(QUALITY)'; out='figures/fig-$(1)/$(QUALITY)/fig-$(1).tmp'; quality='$(QUALITY)'" figures/fig-$(1)/plot.gp
	mv figures/fig-$(1)/$(QUALITY)/fig-$(1).tmp.pdf figures/fig-$(1)/$(QUALITY)/fig-$(1).pdf
	mv figures/fig-$(1)/$(QUALITY)/fig-$(1).tmp.png figures/fig-$(1)/$(QUALITY)/fig-$(1).png
endef
$(eval $(call render_figure,2,$(foreach k,pieces-up pieces-down shape-up shape-down,figures/fig-2/$(QUALITY)/fig-2-$(k).png)))
$(eval $(call render_figure,3,figures/fig-3/$(QUALITY)/fig-3-ring.png $(DATA)/fig-3-labels.tsv))
$(eval $(call render_figure,7,$(foreach k,disk frame framed dome,figures/fig-7/$(QUALITY)/fig-7-$(k).png)))
# fig 12's first row, the disk's states 1, 2, 3, are fig 1's renders A (flat), T (transition), C (dome)
$(eval $(call render_figure,12,$(foreach k,b9 side,$(foreach s,1 2 3,figures/fig-12/$(QUALITY)/fig-12-$(k)-$(s).png)) \
  $(foreach s,A T C,figures/fig-1/$(QUALITY)/fig-1-$(s).png)))

# -- ParaView: an XDMF descriptor beside every output with a mesh, saved shapes or a flow plane ----
XDMF_FIGS := 1 4 8 10 14
XDMF_FILES := $(foreach n,$(XDMF_FIGS),$(DATA)/fig-$(n).xmf)
.PHONY: xdmf
xdmf: $(XDMF_FILES)
all: xdmf
$(DATA)/%.xmf: $(DATA)/%.h5 bin/snapdisk
	./bin/snapdisk xdmf $< -o $@

# -- movies: one cycle frame by frame (OSMesa render + gnuplot clock), frames in parallel by a
#    sub-make (make -j2 movie-10 renders two at a time), encoded by ffmpeg to MP4 (H.264) and GIF --
.PHONY: movie-10 movie-13
movie-10: figures/fig-10/$(QUALITY)/movie-10.mp4 figures/fig-10/$(QUALITY)/movie-10.gif
movie-13: figures/fig-13/$(QUALITY)/movie-13.mp4 figures/fig-13/$(QUALITY)/movie-13.gif
define movie_rule
figures/fig-$(1)/$(QUALITY)/movie-$(1).mp4 figures/fig-$(1)/$(QUALITY)/movie-$(1).gif &: $(DATA)/fig-$(1).h5 figures/movie/frames.sh figures/movie/frame.gp bin/snapdisk
	@mkdir -p figures/fig-$(1)/$(QUALITY)
	rm -rf build/movie-$(1)-$(QUALITY)
	bash figures/movie/frames.sh $(2) $$< build/movie-$(1)-$(QUALITY) > build/movie-$(1)-$(QUALITY).mk
	@echo "movie-$(1): $$$$(wc -l < build/movie-$(1)-$(QUALITY)/frames.tsv) frames"
	$$(MAKE) --no-print-directory -f build/movie-$(1)-$(QUALITY).mk all
	ffmpeg -loglevel error -y -framerate 25 -i build/movie-$(1)-$(QUALITY)/f%04d.png -c:v libx264 -pix_fmt yuv420p -crf 23 \
	  -f mp4 figures/fig-$(1)/$(QUALITY)/movie-$(1).mp4.tmp
	ffmpeg -loglevel error -y -framerate 25 -i build/movie-$(1)-$(QUALITY)/f%04d.png \
	  -vf "fps=12,scale=600:-1:flags=lanczos,split[a][b];[a]palettegen=max_colors=128[p];[b][p]paletteuse" \
	  -f gif figures/fig-$(1)/$(QUALITY)/movie-$(1).gif.tmp
	mv figures/fig-$(1)/$(QUALITY)/movie-$(1).mp4.tmp figures/fig-$(1)/$(QUALITY)/movie-$(1).mp4
	mv figures/fig-$(1)/$(QUALITY)/movie-$(1).gif.tmp figures/fig-$(1)/$(QUALITY)/movie-$(1).gif
	rm -rf build/movie-$(1)-$(QUALITY)
endef
$(eval $(call movie_rule,10,disk))
$(eval $(call movie_rule,13,beads9))
