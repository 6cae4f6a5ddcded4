"""Legacy programs run on real Mesa + freeglut (under Xvfb) and under ``fixedgl run``."""
