# one build output: figures/fig-N/$(QUALITY)/fig-N.png
figures/fig-$(1)/$(QUALITY)/fig-$(1).png:
