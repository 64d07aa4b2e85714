# the fake figure
