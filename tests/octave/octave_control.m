function control = octave_control()
    % whether octave-control is there (loaded): the checks' lft/ss part needs it
    try
        pkg load control
        control = true;
    catch
        printf('octave-control is not installed: the lft/ss check is left out\n');
        control = false;
    end
end
