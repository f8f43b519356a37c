"""Action library: states → joint trajectories and faces, smooth transitions within limits."""
